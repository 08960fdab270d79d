#!/usr/bin/env bash
# Builds phong's f32 functions as a wasm module (wasm/, a thin cdylib wrapper) for
# wasm32-unknown-unknown, runs it under node over a table of cases, and requires every result
# to be bit-identical to the native x86-64 result (phong uses no FMA contraction and no
# target-specific math, so none may differ; pass a ulps bound as check.mjs's third argument
# to relax that).
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v node >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends nodejs >/dev/null
fi
node --version
rustup target add wasm32-unknown-unknown

cd wasm
cargo fmt --check
cargo build --release --locked --target wasm32-unknown-unknown --lib
cargo run --release --locked --bin cases > target/cases.json
node check.mjs target/wasm32-unknown-unknown/release/phong_wasm.wasm target/cases.json 0
