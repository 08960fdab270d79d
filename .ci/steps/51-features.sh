#!/usr/bin/env bash
# Every feature set passes its tests. With no feature (the default `cargo test`) the whole suite
# runs; with every feature it ran as the README's command in .ci/run and in full in
# 30-full.sh. Each feature alone: every test target and example type-checked (a missing
# `cfg` in a test or example fails here), the doctests run (they are where a feature's absence
# shows at run time: the README's examples need `glam` and `proptest`, and each feature's
# docs their own), and the library built for a no_std target. (The unit and integration tests
# of each feature alone are not run: the features are independent files under src/features/
# whose tests run under --all-features, and each would be one more whole test build; the
# step prints what each feature's checks took.)
# The default build's dependency rule (libm only) is checked by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
rustup target add thumbv7em-none-eabihf >/dev/null
start=$SECONDS
cargo test --quiet --no-default-features
echo "ok: no features, the whole suite ($((SECONDS - start)) s)"
for feature in proptest mint bytemuck glam glam034 nalgebra approx; do
  start=$SECONDS
  cargo check --quiet --tests --examples --no-default-features --features "$feature"
  cargo test --quiet --doc --no-default-features --features "$feature"
  if [ "$feature" = proptest ]; then
    # The strategies and the kit are for test suites, which run with std (proptest needs it).
    echo "ok: feature $feature alone (tests and examples checked, doctests run; no no_std build: proptest needs std; $((SECONDS - start)) s)"
    continue
  fi
  cargo build --quiet --release --no-default-features --features "$feature" --target thumbv7em-none-eabihf
  echo "ok: feature $feature alone (tests and examples checked, doctests run, thumbv7em-none-eabihf build; $((SECONDS - start)) s)"
done
