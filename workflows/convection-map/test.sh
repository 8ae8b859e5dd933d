#!/usr/bin/env bash
# The workflow end to end on a tiny sweep of --quick runs: the map merged from six separate runs must
# equal, byte for byte, the one `convection --map --quick` computes in a single process.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../lib.sh"
quietly snakemake -s "$here/Snakefile" -d "$work" -c2 --quiet \
  --config manifest="$here/sweep-quick.tsv" bin="$root/target/release/convection" extra=--quick
"$root/target/release/convection" --quick --map --out "$work/one-process" > /dev/null
diff "$work/results/map/map.csv" "$work/one-process/map.csv"
echo "workflow: the map merged from $(tail -n +2 "$here/sweep-quick.tsv" | wc -l) runs equals the one-process map"
