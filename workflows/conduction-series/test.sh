#!/usr/bin/env bash
# The workflow end to end on a tiny manifest of --quick runs: each series merged from one-value
# sweeps must equal, byte for byte, the one `conduction --sweep` computes in a single process, but
# for the cpu_seconds column, which no seed reproduces.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../lib.sh"
bin="$root/target/release/conduction"
quietly snakemake -s "$here/Snakefile" -d "$work" -c2 --quiet \
  --config manifest="$here/sweep-quick.tsv" bin="$bin" extra=--quick
"$bin" --quick --sweep ct --fr-star --values 0.3,0.5 --out "$work/one-ct" > /dev/null
"$bin" --quick --sweep density --values 0.2,0.4 --out "$work/one-density" > /dev/null
untimed() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
i = rows[0].index("cpu_seconds")
print("\n".join(",".join(r[:i] + r[i + 1:]) for r in rows))
PY
}
for series in ct density; do
  diff <(untimed "$work/results/series/$series/sweep.csv") <(untimed "$work/one-$series/sweep.csv")
done
echo "workflow: both conduction series merged from $(tail -n +2 "$here/sweep-quick.tsv" | wc -l) runs equal the one-process sweeps"
