#!/usr/bin/env bash
# Fuzz every target of fuzz/ (cargo-fuzz, libFuzzer, nightly) for a bounded time, seeded from
# phong::edge; fails on any crash (libFuzzer exits non-zero and saves fuzz/artifacts/<target>/).
# Deterministic by default: a fixed libFuzzer seed and a fixed number of runs per target on the
# freshly written seed corpus, so CI explores the same inputs every time and a red run is a
# reproducible regression, not luck (FUZZ_SEED and FUZZ_RUNS change them; FUZZ_SECONDS caps the
# time per target, default 60). Cold build 1-4 min on the shared 2-core VM.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
secs="${FUZZ_SECONDS:-60}"
seed="${FUZZ_SEED:-1}"
runs="${FUZZ_RUNS:-1000000}"
start=$(date +%s)

# The nightly and cargo-fuzz are pinned, so a red run is the code's, not a new toolchain's.
nightly=$(cat .ci/nightly)
fuzz_version=0.13.2
rustup toolchain list | grep -q "^$nightly" || rustup toolchain install "$nightly" --profile minimal
if [ "$(cargo fuzz --version 2>/dev/null)" != "cargo-fuzz $fuzz_version" ]; then
  cargo install cargo-fuzz --version "$fuzz_version" --locked
fi
cargo fuzz --version

# The seed corpus comes from the one edge-case list, written fresh on every run.
cargo run --quiet --example fuzz_seeds

nice cargo "+$nightly" fuzz build
built=$(date +%s)
echo "fuzz build: $((built - start)) s"

targets=$(cargo "+$nightly" fuzz list)
for t in $targets; do
  log="target/fuzz-$t.log"
  mkdir -p target
  if ! nice cargo "+$nightly" fuzz run "$t" "fuzz/corpus/$t" -- -seed="$seed" -runs="$runs" \
      -max_total_time="$secs" \
      >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "fuzz target $t crashed; artifact under fuzz/artifacts/$t/" >&2
    exit 1
  fi
  printf '%-12s %s\n' "$t" "$(grep -E '^Done [0-9]+ runs' "$log" | tail -n 1)"
done
echo "fuzz total: $(( $(date +%s) - start )) s"
