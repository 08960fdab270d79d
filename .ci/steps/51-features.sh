#!/usr/bin/env bash
# The optional interop features, each on its own: the library and its unit tests type-checked
# on the host, and the library built for a no_std target. (`cargo test --all-features`, the
# README's command, runs those tests; each feature's module depends on no other feature, so
# what running them again feature by feature could find is a missing `cfg`, which the check
# finds. Six test builds, one per feature, took 13 to 17 minutes on the 2-core VM; the checks
# take about one.) The default build's dependency rule (libm only) is checked by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/../.."
rustup target add thumbv7em-none-eabihf >/dev/null
# faithful-f32 is not interop: it makes every target use the faithful tier's f32-only kernel
# (the Cortex-M4F's, which the thumbv7em build below uses in any case).
for feature in mint bytemuck glam glam034 nalgebra approx faithful-f32; do
  cargo check --quiet --lib --tests --no-default-features --features "$feature"
  cargo build --quiet --release --no-default-features --features "$feature" --target thumbv7em-none-eabihf
  echo "ok: feature $feature (library and tests checked, thumbv7em-none-eabihf build)"
done
