#!/usr/bin/env bash
# Runs every notebook here top to bottom, headless, with the evcxr Rust kernel: a cell that fails or
# panics fails the run (evcxr.toml sets preserve_vars_on_panic = false). The notebooks stay as
# committed, outputs cleared (this script checks that too). Installs what it needs when missing:
# evcxr_jupyter (cargo, about 8 minutes), its kernel, and nbclient's `jupyter execute` (pip, into
# target/notebook-venv). The first notebook builds the engine into target/evcxr (a few minutes);
# the others reuse it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
venv="$root/target/notebook-venv"
if ! command -v evcxr_jupyter >/dev/null 2>&1; then
  echo "installing evcxr_jupyter (first run only, about 8 minutes)"
  cargo install evcxr_jupyter --locked --quiet
fi
if [ ! -x "$venv/bin/jupyter-execute" ]; then
  echo "installing nbclient into target/notebook-venv (first run only)"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet nbclient
fi
export PATH="$venv/bin:$PATH"
if ! jupyter kernelspec list 2>/dev/null | grep -q '^ *rust '; then
  evcxr_jupyter --install > /dev/null
fi
mkdir -p "$root/target/evcxr" # the persistent build folder of evcxr.toml
cd "$here"
python3 - <<'PY'
import glob, json, sys
dirty = [f for f in glob.glob("*.ipynb")
         if any(c.get("outputs") or c.get("execution_count") for c in json.load(open(f))["cells"])]
if dirty:
    sys.exit(f"commit notebooks with outputs cleared: {', '.join(dirty)}")
PY
for nb in *.ipynb; do
  start=$SECONDS
  jupyter execute --timeout=1800 "$nb" > "$root/target/notebook-$nb.log" 2>&1 || {
    cat "$root/target/notebook-$nb.log"; echo "notebook $nb failed"; exit 1; }
  echo "notebook $nb: ran top to bottom in $((SECONDS - start)) s"
done
