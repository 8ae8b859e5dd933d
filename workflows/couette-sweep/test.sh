#!/usr/bin/env bash
# The workflow end to end on a tiny sweep of --quick runs: the sweep merged from eleven separate runs
# must equal, byte for byte, the one `couette --sweep --quick` computes in a single process.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../lib.sh"
quick="--quick --runs 1 --blocks 4"
quietly snakemake -s "$here/Snakefile" -d "$work" -c2 --quiet \
  --config manifest="$here/sweep-quick.tsv" bin="$root/target/release/couette" extra="$quick"
"$root/target/release/couette" $quick --n 400 --sweep --out "$work/one-process" > /dev/null
diff "$work/results/sweep/sweep.csv" "$work/one-process/sweep.csv"
echo "workflow: the sweep merged from $(tail -n +2 "$here/sweep-quick.tsv" | wc -l) runs equals the one-process sweep"
