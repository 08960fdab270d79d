#!/usr/bin/env bash
# The library's Cargo features build in combination (`cargo hack --feature-powerset`): every
# feature alone and every pair, on the host. Pairs, not the whole powerset: the features are
# independent files under src/features/, and the 2^8 combinations took over 20 minutes on the
# 2-core VM. The no_std target gets each feature alone in 51-features.sh (built, not only
# checked); the features hold no target-specific code, so pairs are checked once, on the host
# (for both targets they took another 1.5 minutes). `wgsl` is left out of the pairs: it is WGSL
# source as string constants (src/wgsl/), which no other feature's code reads; 51-features.sh
# builds and tests it alone.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
hack_version=0.6.46
if [ "$(cargo hack --version 2>/dev/null)" != "cargo-hack $hack_version" ]; then
  cargo install cargo-hack --version "$hack_version" --locked
fi
export CARGO_TARGET_DIR=target/powerset
cargo hack --feature-powerset --depth 2 --exclude-features default,wgsl --no-dev-deps check --lib --quiet
echo "ok: every feature and every pair of features builds on the host"
