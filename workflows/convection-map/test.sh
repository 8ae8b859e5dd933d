#!/usr/bin/env bash
# The workflow end to end on tiny sweeps of --quick runs: the map merged from six separate runs must
# equal, byte for byte, the one `convection --map --quick` computes in a single process, and the
# onset merged from nine the one of `convection --onset --quick`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../lib.sh"
quietly snakemake -s "$here/Snakefile" -d "$work" -c2 --quiet \
  --config manifest="$here/sweep-quick.tsv" bin="$root/target/release/convection" extra=--quick
"$root/target/release/convection" --quick --map --out "$work/one-process" > /dev/null
diff "$work/results/map/map.csv" "$work/one-process/map.csv"
echo "workflow: the map merged from $(tail -n +2 "$here/sweep-quick.tsv" | wc -l) runs equals the one-process map"
quietly snakemake -s "$here/Snakefile" -d "$work/onset" -c2 --quiet \
  --config manifest="$here/onset-quick.tsv" bin="$root/target/release/convection" extra=--quick mode=onset
"$root/target/release/convection" --quick --onset --out "$work/one-process-onset" > /dev/null
for f in onset.csv onset_runs.csv; do
  diff "$work/onset/results/onset/$f" "$work/one-process-onset/$f"
done
echo "workflow: the onset merged from $(tail -n +2 "$here/onset-quick.tsv" | wc -l) runs equals the one-process onset"
