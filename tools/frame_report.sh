#!/usr/bin/env bash
# The frame figures and the batch goals from one command, on an x86-64 host: every loop of
# bench/benches/frame/mod.rs timed on the default target and with `-C target-cpu=native`
# (examples/frame_rounds.rs, both builds run alternately REPS times, 1024² and 3840×2160), its
# instructions per pixel on SSE2 and on AVX2 (`x86-64-v3`, which valgrind runs where it cannot
# run AVX-512), and the goals of the batch kernels judged on those figures. Prints markdown:
# the machine and commit first, then the tables (tools/frame_report.py).
#
#   bash tools/frame_report.sh        # 5 runs of each build: about 4 minutes on 2 cores, built
#   bash tools/frame_report.sh 9
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
cargo build -q --release --example frame_rounds
RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native \
  cargo build -q --release --example frame_rounds
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD -- src bench examples || commit="$commit with uncommitted changes"
wide=$(rustc --print cfg -C target-cpu=native | grep -o 'avx512f\|avx2' | sort -u | tail -n 1 |
  sed 's/avx512f/AVX-512/; s/avx2/AVX2/')
echo "Commit $commit, $(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) cores of" \
  "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)," \
  "whose widest vectors for \`-C target-cpu=native\` are ${wide:-SSE2} (16 lanes with AVX2" \
  "or AVX-512, 8 on the default target)."
echo
echo '```text'
uptime
for _ in $(seq "$reps"); do
  target/release/examples/frame_rounds 8 big >>"$out/default"
  target/native/release/examples/frame_rounds 8 big >>"$out/native"
done
uptime
echo '```'
echo
# Their builds and any failure (valgrind missing, say) go to standard error.
bash tools/instr_per_pixel.sh >"$out/sse2"
RUSTFLAGS="-C target-cpu=x86-64-v3" CARGO_TARGET_DIR=target/v3 \
  bash tools/instr_per_pixel.sh >"$out/avx2"
python3 tools/frame_report.py "$out" "$reps"
