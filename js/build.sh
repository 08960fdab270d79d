#!/usr/bin/env bash
# Builds the npm package's contents into js/pkg/: the crate for wasm32-unknown-unknown
# (release profile: opt-level 3, LTO) with the `simd128` target feature (128-bit SIMD, run by
# every current browser and node: the batch kernels vectorise four f32 lanes), then
# wasm-bindgen's `web` target (an ES module, its `.wasm` and TypeScript definitions). With
# WASM_OPT=1, binaryen's `wasm-opt -O3` then runs on the module (npm `binaryen` or Debian
# `binaryen`): off by default, because Debian 12's binaryen 108 made it larger (896 699 bytes
# against 835 764, 224 KB gzipped against 178 KB) and no faster in `node bench/browser.mjs`.
# With FULL=1, the `full` feature: every tier of the crate (the near-mirror tiers, Spherical
# Gaussian, Schlick's, the integer powers) beside the default package's faithful, exact and
# fast, at about 36 KB of module per tier (see doc/js.md).
# `node.js` loads the same files under node.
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
features=()
if [ "${FULL:-0}" = 1 ]; then features=(--features full); fi
RUSTFLAGS="-C target-feature=+simd128" \
  cargo build --release --locked --target wasm32-unknown-unknown --lib "${features[@]}"
rm -rf pkg
wasm-bindgen --target web --out-dir pkg --out-name phong \
  target/wasm32-unknown-unknown/release/phong_js.wasm
# wasm-bindgen writes a .gitignore of its own into pkg/; npm would read it and leave the
# package empty.
rm -f pkg/.gitignore pkg/package.json
if [ "${WASM_OPT:-0}" = 1 ]; then
  # The features rustc's wasm32 output and simd128 use, so binaryen validates and keeps them.
  wasm-opt -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-multivalue --enable-reference-types \
    pkg/phong_bg.wasm -o pkg/phong_bg.wasm
fi
ls -l pkg
