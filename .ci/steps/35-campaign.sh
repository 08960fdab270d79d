#!/usr/bin/env bash
# The seeded adversarial campaign (tests/it/campaign.rs), long run, in release: every documented
# claim checked on the campaign's own generators (random bit patterns, one-ulp steps around
# thresholds and special values, random rotations of the edge configurations). Prints the
# evaluations, claims checked and violations; fails on any violation. Reuses the release
# dev-dependencies built by 30-tiers.sh. About 2 minutes on the project's 2-core VM.
set -euo pipefail
cd "$(dirname "$0")/../.."
PHONG_CAMPAIGN=long nice cargo test --release --all-features --test it campaign:: -- --nocapture
