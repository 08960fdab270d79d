#!/usr/bin/env bash
# The optional interop features, each on its own: tested on the host and built for a
# no_std target. The default build's dependency rule (libm only) is checked by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/../.."
rustup target add thumbv7em-none-eabihf >/dev/null
for feature in mint bytemuck glam glam034 nalgebra approx; do
  cargo test --quiet --lib --no-default-features --features "$feature"
  cargo build --quiet --release --no-default-features --features "$feature" --target thumbv7em-none-eabihf
  echo "ok: feature $feature (tests, thumbv7em-none-eabihf build)"
done
