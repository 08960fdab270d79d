#!/usr/bin/env bash
# The README's pictures (doc/img/) must be exactly what the spheres example renders: regenerate
# them and fail if any file changed (after changing the model or the tiers, rerun the command
# below and commit the images).
set -euo pipefail
cd "$(dirname "$0")/../.."

# The dev profile reuses what `cargo test` built; it renders the same bytes as --release (no
# fast-math, no FMA contraction), in about 4 s instead of a 75 s cold release build.
cargo run --locked --example spheres -- doc/img 128
if ! git diff --exit-code --stat -- doc/img; then
  echo "doc/img is stale: run 'cargo run --release --example spheres -- doc/img 128' and commit" >&2
  exit 1
fi
