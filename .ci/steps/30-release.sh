#!/usr/bin/env bash
# The whole test suite in release, with every feature: what `cargo test` in a debug build runs
# on a subset runs here in full (the batch and G-buffer bit-equality tests over every registered
# composition, not the spanning set of debug builds: see
# `registry::for_each_composition_spanning`), and the white-furnace and exponent-conversion
# tables are printed into the log. The release build of the library and its dependencies is
# the one the later release steps (tiers, faithful, campaign) reuse: they pass the same
# `--all-features`. With cargo-nextest (if installed) the unit and integration tests run side by
# side; without it, `cargo test` runs them one binary after the other.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run --release --all-features --lib --test it --no-fail-fast \
    -E 'not (test(/^furnace::/) | test(/^conversion::/))'
else
  echo "cargo-nextest not installed: cargo test instead"
  cargo test --release --all-features --lib --test it -- --skip furnace:: --skip conversion::
fi
cargo test --release --all-features --test it -- furnace:: conversion:: --nocapture --test-threads 1
