#!/usr/bin/env bash
# Precision tiers: the exhaustive release-mode sweep behind Fast::MAX_REL_ERROR_F32 (every f32
# in (0, 1) with aimed exponents, grids near 1, the near-mirror form). About 5 minutes on the
# project's 2-core VM; exits non-zero if the bound or the flush rule breaks.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo run --release --example fast_sweep
