#!/usr/bin/env bash
# Builds the npm package's contents into js/pkg/: the crate for wasm32-unknown-unknown
# (release profile: opt-level 3, LTO), then wasm-bindgen's `web` target (an ES module, its
# `.wasm` and TypeScript definitions). `node.js` loads the same files under node.
# Needs `wasm-bindgen` of exactly the version pinned in Cargo.toml:
#   cargo install wasm-bindgen-cli --version 0.2.129 --locked
set -euo pipefail
cd "$(dirname "$0")"
want=$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' Cargo.toml)
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')
if [ "$have" != "$want" ]; then
  echo "wasm-bindgen $want is needed (found '${have:-none}'):" >&2
  echo "  cargo install wasm-bindgen-cli --version $want --locked" >&2
  exit 1
fi
cargo build --release --locked --target wasm32-unknown-unknown --lib
rm -rf pkg
wasm-bindgen --target web --out-dir pkg --out-name phong \
  target/wasm32-unknown-unknown/release/phong_js.wasm
# wasm-bindgen writes a .gitignore of its own into pkg/; npm would read it and leave the
# package empty.
rm -f pkg/.gitignore pkg/package.json
ls -l pkg
