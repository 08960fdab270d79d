#!/usr/bin/env bash
# The minimum supported Rust version, read from `rust-version` in Cargo.toml: the library, with
# and without the interop features, must build on it. (The `proptest` feature follows
# proptest's own MSRV, and dev-dependencies are not covered.)
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
msrv=$(sed -n 's/^rust-version *= *"\([0-9.]*\)".*/\1/p' Cargo.toml)
[ -n "$msrv" ] || { echo "no rust-version in Cargo.toml" >&2; exit 1; }
rustup toolchain list | grep -q "^$msrv" || rustup toolchain install "$msrv" --profile minimal
export CARGO_TARGET_DIR=target/msrv
cargo "+$msrv" check --lib --locked
cargo "+$msrv" check --lib --locked --features mint,bytemuck,glam,glam034,nalgebra,approx
echo "ok: the library builds on Rust $msrv"
