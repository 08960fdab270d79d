#!/usr/bin/env bash
# The harness crates beside the library (each its own workspace): fmt and clippy -D warnings,
# as the library gets in .ci/run. The shared test support (crates/support) is a member of the
# library's workspace and is covered there.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
rustup target add thumbv7em-none-eabihf wasm32-unknown-unknown >/dev/null
for crate in fuzz embedded wasm size; do
  (cd "$crate" && cargo fmt --check)
done
# fuzz: the checks library and the targets build on stable for clippy (libFuzzer's runtime is
# only linked by `cargo fuzz`, on the pinned nightly).
(cd fuzz && cargo clippy --quiet --all-targets -- -D warnings)
# embedded and size build for thumbv7em-none-eabihf (their .cargo/config.toml says so).
(cd embedded && cargo clippy --quiet --release --locked -- -D warnings)
(cd size && cargo clippy --quiet --release --locked --config .cargo/config.toml -- -D warnings)
(cd wasm && cargo clippy --quiet --all-targets --locked -- -D warnings)
echo "ok: fmt and clippy on fuzz, embedded, wasm, size"
