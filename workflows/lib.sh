# What the workflow tests share (sourced by each workflow's test.sh): puts snakemake on PATH,
# installing it into target/snakemake-venv on first use, and makes a scratch folder removed at exit.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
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
# Runs a command with its output kept back, shown only if it fails.
quietly() {
  "$@" > "$work/quietly.log" 2>&1 || { cat "$work/quietly.log"; return 1; }
}
