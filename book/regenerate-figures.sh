#!/usr/bin/env bash
# Remakes every figure of the book with the chapter binaries, as figures.tsv lists them (figure,
# binary, arguments or - for none, the file the run writes), and copies each into src/figures. Each
# distinct command runs once, in order, from the repository root, into out/figures/<binary>_<args>/
# (the arguments without dashes, other characters as _). A row whose figure is - is a run that a
# later row needs (a sweep that a --merge row reads). A full pass has not been timed; the longest
# commands (the convection onset, the Couette sweep) take 15–20 minutes each on two cores; `--list` prints the
# commands without running them, and `--only BINARY` remakes one binary's figures.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
mode="run"; only=""
case "${1:-}" in
  --list) mode="list" ;;
  --only) only="${2:?--only needs a binary name}" ;;
  "") ;;
  *) echo "usage: $0 [--list | --only BINARY]"; exit 2 ;;
esac
cd "$root"
[ "$mode" = list ] || cargo build --release --bins --quiet
mkdir -p out/figures
declare -A done_runs=()
tail -n +2 "$here/figures.tsv" | while IFS=$'\t' read -r figure binary arguments file; do
  [ -z "$only" ] || [ "$only" = "$binary" ] || continue
  [ "$arguments" != "-" ] || arguments=""
  words=" ${arguments//-/}"
  slug="$binary$(echo "$words" | tr -c 'a-zA-Z0-9_\n' '_')"
  out="out/figures/$slug"
  if [ "$mode" = list ]; then
    echo "$figure <- $binary $arguments ($out/$file)"
    continue
  fi
  if [ -z "${done_runs[$slug]:-}" ]; then
    echo "running: $binary $arguments"
    # shellcheck disable=SC2086 # the arguments are words
    "target/release/$binary" $arguments --out "$out" > "$out.log" 2>&1 || {
      cat "$out.log"; exit 1; }
    done_runs[$slug]=1
  fi
  [ "$figure" = "-" ] || cp "$out/$file" "$here/src/figures/$figure"
done
