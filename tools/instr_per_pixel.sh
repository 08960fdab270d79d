#!/usr/bin/env bash
# Instructions per pixel of every frame loop in bench/benches/frame/mod.rs (1024² pixels, one pass),
# counted by callgrind: (Ir of the loop − Ir of `frame-none`) / 1024². Load-independent, unlike
# the criterion times of `cargo bench -p phong-bench --bench frame`.
#
#   bash tools/instr_per_pixel.sh            # every loop
#   bash tools/instr_per_pixel.sh roof soa-dir-fast
#   RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native bash tools/instr_per_pixel.sh
#   (valgrind does not run AVX-512 code: on such a host count with -C target-cpu=x86-64-v3)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --example pow_count >&2
bin=${CARGO_TARGET_DIR:-target}/release/examples/pow_count
ir() {
  local out n log
  out=$(mktemp)
  log=$(valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "$1" 2>&1)
  rm -f "$out"
  n=$(sed -n 's/.*refs: *//p' <<<"$log" | tr -d ,)
  if [ -z "$n" ] || grep -q "unhandled instruction\|SIGILL" <<<"$log"; then
    # valgrind stops at instructions it does not know (AVX-512 among them).
    echo "callgrind could not run '$bin $1' (built for AVX-512? try -C target-cpu=x86-64-v3)" >&2
    exit 1
  fi
  echo "$n"
}
if [ $# -eq 0 ]; then
  set -- roof glam-dir glam-point soa-dir-fast aos-dir-fast soa-dir-default aos-dir-default \
    soa-point-fast aos-point-fast soa-point-default gbuffer-point-fast-perspective \
    gbuffer-point-fast-textured gbuffer-dir-fast-perspective \
    scalar-dir-fast scalar-dir-fast-4 scalar-point-fast scalar-point-fast-4 \
    soa-dir-fast-4 soa-dir-fast-16 soa-point-fast-4 soa-point-fast-16
fi
base=$(ir frame-none)
px=$((1024 * 1024))
echo "| loop | instructions per pixel |"
echo "|---|---:|"
for w in "$@"; do
  n=$(ir "$w")
  awk -v w="$w" -v n="$n" -v b="$base" -v px="$px" 'BEGIN { printf "| %s | %.1f |\n", w, (n - b) / px }'
done
