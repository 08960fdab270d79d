#!/usr/bin/env bash
# Instructions per call of the per-hit functions of examples/geometry_count.rs (glam's arithmetic
# and the crate's, each an out-of-line function called once per hit, in one binary), counted by
# callgrind: the function's inclusive Ir (callgrind_annotate) / hits. Load-independent.
#
#   bash tools/instr_per_hit.sh            # every workload
#   bash tools/instr_per_hit.sh glam-v phong-v
#   BIN=path/to/geometry_count bash tools/instr_per_hit.sh   # an already built binary
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cargo build --release --example geometry_count >&2
  BIN=${CARGO_TARGET_DIR:-target}/release/examples/geometry_count
fi
if [ $# -eq 0 ]; then
  set -- glam-v glam-v-or-zero phong-v phong-v-perspective glam-ld phong-ld glam-h phong-h \
    phong-h-fast glam-hit phong-hit phong-hit-fast
fi
echo "| workload | instructions per call |"
echo "|---|---:|"
for w in "$@"; do
  out=$(mktemp)
  hits=$(valgrind --tool=callgrind --callgrind-out-file="$out" "$BIN" "$w" 2>/dev/null |
    sed -n 's/.*: \([0-9]*\) hits/\1/p')
  # The workload's function: its name with `_` for `-` (phong-hit-fast calls phong_hit too).
  f=$(tr - _ <<<"${w%-fast}")
  case $w in phong-h-fast) f=phong_h_fast ;; glam-hit) f=glam_hit_call ;; esac
  # Functions of the same code are merged under one of their names (phong_h, phong_h_fast).
  ir=$(callgrind_annotate --inclusive=yes --threshold=100 "$out" 2>/dev/null |
    grep -E ":geometry_count::($f|${f%_fast}|${f}_fast) \[" | awk '{ gsub(",", "", $1); print $1; exit }')
  rm -f "$out"
  awk -v w="$w" -v ir="$ir" -v n="$hits" 'BEGIN { printf "| %s | %.1f |\n", w, ir / n }'
done
