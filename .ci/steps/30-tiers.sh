#!/usr/bin/env bash
# Precision tiers: the release-mode sweep behind Fast::MAX_REL_ERROR_F32 (every 3rd f32 in (0, 1)
# with exponents aimed over the whole range of a*log2(c), grids near 1, the near-mirror form;
# `-- --full` checks every f32). Exits non-zero if the bound or the flush rule breaks.
# Measured on the project's 2-core VM: 33 s for the sweep, plus the release build of the
# library and its dependencies, which 31-faithful.sh and 35-campaign.sh reuse (the same
# `--all-features`).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo run --release --all-features --example fast_sweep
