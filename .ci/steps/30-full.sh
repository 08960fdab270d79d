#!/usr/bin/env bash
# The tests that a debug build runs on a subset, in full: the batch and G-buffer bit-equality
# tests over every registered composition (debug builds take the spanning set of
# `registry::for_each_composition_spanning`), and the sweeps that debug builds thin out (they
# read `cfg!(debug_assertions)`). Built as the README's command builds (unoptimised, every
# feature, the dependencies reused from its build) with phong's own debug assertions off: a
# release build of every composition's kernels took over 7 CPU minutes on the 2-core VM
# without finishing. The white-furnace and exponent-conversion tables are printed into the
# log from the same build. With cargo-nextest (if installed) the unit and integration tests
# run side by side; without it, `cargo test` runs one binary after the other.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
full=(--all-features
  --config 'profile.dev.package.phong.debug-assertions=false'
  --config 'profile.test.package.phong.debug-assertions=false')
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run "${full[@]}" --lib --test it --no-fail-fast \
    -E 'not (test(/^furnace::/) | test(/^conversion::/))'
else
  echo "cargo-nextest not installed: cargo test instead"
  cargo test "${full[@]}" --lib --test it -- --skip furnace:: --skip conversion::
fi
cargo test "${full[@]}" --test it -- furnace:: conversion:: --nocapture --test-threads 1
