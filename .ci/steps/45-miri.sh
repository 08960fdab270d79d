#!/usr/bin/env bash
# The library's unit tests under Miri (UB and arithmetic checks of the interpreter), on nightly.
# libm's inline-asm sqrt is not supported by Miri, so libm is built with its soft floats.
# The proptest-heavy and sweep-heavy integration suites are left out, and the unit tests that
# sweep many inputs (batch equality over every composition, the normalisation and albedo
# quadrature sweeps) say so themselves with `#[cfg_attr(miri, ignore = ...)]`: interpreted,
# they took over 6 minutes for arithmetic that the native tests already cover. The nightly is
# pinned in .ci/nightly.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
start=$(date +%s)
nightly=$(cat .ci/nightly)
rustup toolchain list | grep -q "^$nightly" || rustup toolchain install "$nightly" --profile minimal
rustup component add miri rust-src --toolchain "$nightly"
cargo "+$nightly" miri setup
MIRIFLAGS="${MIRIFLAGS:--Zmiri-strict-provenance}" \
  nice cargo "+$nightly" miri test --lib --features libm/force-soft-floats
MIRIFLAGS="${MIRIFLAGS:--Zmiri-strict-provenance}" \
  nice cargo "+$nightly" miri test --test it regressions:: --features libm/force-soft-floats
echo "miri total: $(( $(date +%s) - start )) s"
