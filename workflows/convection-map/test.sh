#!/usr/bin/env bash
# The workflow end to end on a tiny sweep of --quick runs: the map merged from six separate runs must
# equal, byte for byte, the one `convection --map --quick` computes in a single process. Installs
# snakemake into target/snakemake-venv if it is missing.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="$root/target/snakemake-venv"
if ! command -v snakemake >/dev/null 2>&1; then
  if [ ! -x "$venv/bin/snakemake" ]; then
    echo "installing snakemake into target/snakemake-venv (first run only, about 30 s)"
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet snakemake
  fi
  PATH="$venv/bin:$PATH"
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
snakemake -s "$here/Snakefile" -d "$work" -c2 --quiet \
  --config manifest="$here/sweep-quick.tsv" bin="$root/target/release/convection" extra=--quick
"$root/target/release/convection" --quick --map --out "$work/one-process" > /dev/null
diff "$work/results/map/map.csv" "$work/one-process/map.csv"
echo "workflow: the map merged from $(tail -n +2 "$here/sweep-quick.tsv" | wc -l) runs equals the one-process map"
