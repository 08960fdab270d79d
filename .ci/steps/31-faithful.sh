#!/usr/bin/env bash
# The faithful tier (precision::Faithful, the default): the exhaustive release-mode sweep behind
# Faithful::MAX_ULPS_F32 (every f32 c in (0, 1] for 14 exponents from 1 to 1e6, against the
# f64 pow; a sample for the near-mirror form), on two threads, for each of its two f32 kernels
# (the f64 one this host uses by default, and with the `phong_faithful_f32` cfg the f32-only one
# of the Cortex-M4F), then their worst points confirmed at 50 digits with mpmath
# (tools/faithful_check.py). Exits non-zero if the bound breaks, if a
# reversal of monotonicity exceeds one ulp, or if mpmath disagrees with the sweep.
# Timing: see doc/precision.md (2.5e9 points against the reference, 1.3e10 checked to be 0;
# an estimated 4 minutes on two idle cores of the project's VM).
set -euo pipefail
cd "$(dirname "$0")/../.."

cargo run --release --locked --all-features --example faithful_sweep -- --worst | tee target/faithful_sweep.txt
# The f32-only kernel on this host: the `phong_faithful_f32` cfg, in a target directory of its
# own (a RUSTFLAGS change would otherwise rebuild the shared release build). RUSTFLAGS rebuild
# every dependency, and an example builds every dev-dependency, though the sweep runs phong,
# phong-support (a workspace member) and libm only: the other dependencies are built
# unoptimised (`package."*"`, which leaves the workspace members alone), libm optimised as
# everywhere else. phong's own code, the kernel whose bits are checked, is the release build.
RUSTFLAGS="--cfg phong_faithful_f32" CARGO_TARGET_DIR=target/faithful-f32 \
  cargo run --release --locked --example faithful_sweep \
  --config 'profile.release.package."*".opt-level = 0' \
  --config 'profile.release.package.libm.opt-level = 3' \
  -- --worst | tee target/faithful_sweep_f32.txt
if ! python3 -c 'import mpmath' 2>/dev/null; then
  python3 -m pip install --quiet mpmath || pip install --quiet --break-system-packages mpmath
fi
python3 tools/faithful_check.py < target/faithful_sweep.txt
python3 tools/faithful_check.py < target/faithful_sweep_f32.txt
