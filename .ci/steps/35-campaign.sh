#!/usr/bin/env bash
# The seeded adversarial campaign (tests/campaign.rs), long run, in release: every documented
# claim checked on the campaign's own generators (random bit patterns, one-ulp steps around
# thresholds and special values, random rotations of the edge configurations). Prints the
# evaluations, claims checked and violations; fails on any violation. A test binary of its own
# (not a module of tests/it), so this release build compiles the campaign alone, not every
# module of the integration binary; it reuses the release dev-dependencies built by 30-tiers.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
PHONG_CAMPAIGN=long nice cargo test --release --all-features --test campaign -- --nocapture
