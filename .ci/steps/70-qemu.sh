#!/usr/bin/env bash
# Runs the test firmware (embedded/) on an emulated Cortex-M4F: QEMU's mps2-an386 board.
# The firmware runs phong's reference cases and invariant checks in f32 and f64 and exits
# non-zero (via semihosting) on any failure or panic; this step fails with it. Then the cost
# firmware (embedded/src/bin/cost.rs) prints the instructions per evaluation of each precision
# tier and per shaded pixel, counted under -icount (the table in doc/embedded-wasm.md); it fails
# if its calibration on code of known length does not hold.
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v qemu-system-arm >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
fi
qemu-system-arm --version | head -1
rustup target add thumbv7em-none-eabihf

# cargo reads .cargo/config.toml (target, linker script, QEMU runner) from the current
# directory, so build and run from embedded/.
cd embedded
cargo fmt --check
cargo build --release --locked --bins
timeout 300 cargo run --release --locked
timeout 120 cargo run --release --locked --bin cost
