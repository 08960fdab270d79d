#!/usr/bin/env bash
# The JavaScript package (js/): builds it with wasm-bindgen, then runs its node tests
# (`node --test`): results bit-equal to the native crate on shared cases, errors thrown as JS
# Errors, whole buffers and zero-copy frames shaded, `npm pack` installable and type-checked, and
# the demo page in headless chromium matching the native render; the full build (every tier)
# against the native cases too. Installs what is missing: node and npm, chromium,
# wasm-bindgen-cli at the version js/Cargo.toml pins (a cold `cargo install` is most of this
# step's time; see doc/js.md).
set -euo pipefail
cd "$(dirname "$0")/../.."

missing=()
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
[ -x /usr/bin/chromium ] || missing+=(chromium)
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
node --version
rustup target add wasm32-unknown-unknown

want=$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' js/Cargo.toml)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$want" ]; then
  start=$SECONDS
  # Only the `wasm-bindgen` binary, without its TLS feature (it downloads nothing here), and
  # unoptimised: a third of the CPU time of the default install, and the same output files
  # (compared byte for byte; it processes the module in under a second).
  cargo install wasm-bindgen-cli --version "$want" --locked \
    --debug --no-default-features --bin wasm-bindgen
  echo "wasm-bindgen-cli $want installed in $((SECONDS - start)) s"
fi

cd js
cargo fmt --check
cargo clippy --locked --all-targets -- -D warnings
cargo clippy --locked --all-targets --features full -- -D warnings
cargo test --locked
cargo test --locked --features full
npm ci --no-audit --no-fund
# The full build (every tier, FULL=1) against the native cases of every tier, then the default
# package, which pkg/ is left holding, against its own, with every test.
FULL=1 bash build.sh
cargo run --release --locked --features full --bin cases -- target/js-cases
node --test test/native.test.mjs test/frame.test.mjs
bash build.sh
cargo run --release --locked --bin cases -- target/js-cases
PHONG_REQUIRE_BROWSER=1 node --test test/*.test.mjs
