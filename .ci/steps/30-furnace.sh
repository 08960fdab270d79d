#!/usr/bin/env bash
# White-furnace and exponent-conversion tables: run the tests in release and print the tables
# into the CI log (they also run, unprinted, in `cargo test --all-features`). About 20 s on the
# 2-core VM, most of it compiling.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo test --release --test it -- furnace:: conversion:: --nocapture --test-threads 1
