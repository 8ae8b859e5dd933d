#!/usr/bin/env bash
# Compares two builds of the engine's `speed` example in pairs, both at once, one on each core
# (taskset), the cores swapped from pair to pair, so that the load of
# the host, which moves a single run by tens of per cent on a shared machine, falls on both.
#
#   book/speed-pairs.sh OLD NEW PAIRS N RHO
#
# OLD and NEW are paths to built `speed` binaries (`cargo build --release -p engine --example speed`,
# then copy target/release/examples/speed aside for each commit). Prints each pair's rates and the
# ratio NEW/OLD, then the range, the median and how many pairs NEW won. Run OLD against itself first:
# that range is the resolution of one pair on the day.
set -euo pipefail
if [ $# -ne 5 ]; then
  echo "usage: $0 OLD NEW PAIRS N RHO" >&2; exit 2
fi
old=$1 new=$2 pairs=$3 n=$4 rho=$5
for b in "$old" "$new"; do
  [ -x "$b" ] || { echo "error: $b is not an executable speed binary" >&2; exit 2; }
done
[[ $pairs =~ ^[1-9][0-9]*$ ]] || { echo "error: PAIRS must be a positive integer, got $pairs" >&2; exit 2; }
[ "$(nproc)" -ge 2 ] || { echo "error: the pairs need two cores, this machine has $(nproc)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
rate() { grep -o '[0-9.]* M collisions/s' "$1" | cut -d' ' -f1; }
echo "pair old new new/old"
for k in $(seq 1 "$pairs"); do
  core_old=$(( k % 2 )) core_new=$(( (k + 1) % 2 ))
  taskset -c "$core_old" "$old" "$n" "$rho" > "$out/old" 2>&1 & p_old=$!
  taskset -c "$core_new" "$new" "$n" "$rho" > "$out/new" 2>&1 & p_new=$!
  s_old=0 s_new=0
  wait "$p_old" || s_old=$?
  wait "$p_new" || s_new=$?
  if [ "$s_old" -ne 0 ] || [ "$s_new" -ne 0 ]; then
    echo "a run failed (old: exit $s_old, new: exit $s_new):" >&2; cat "$out/old" "$out/new" >&2; exit 1
  fi
  a=$(rate "$out/old") b=$(rate "$out/new")
  echo "$k $a $b $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", b / a }')" | tee -a "$out/pairs"
done
cut -d' ' -f4 "$out/pairs" | sort -g | awk '
  { r[NR] = $1; if ($1 > 1) won++ }
  END {
    median = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
    printf "%d pairs: new/old %.3f to %.3f, median %.3f, new faster in %d\n", NR, r[1], r[NR], median, won
  }'
