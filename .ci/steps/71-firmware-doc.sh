#!/usr/bin/env bash
# The minimal Cortex-M4F firmware of doc/embedded-wasm.md, built as written: its four files
# (the fenced blocks whose info string names a path) are extracted from the page into a fresh
# directory and built for thumbv7em-none-eabihf in release, with `phong` patched to this
# checkout (the page depends on the published crate). Fails if a block is missing or the build
# fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python3 - "$dir" <<'PY'
import pathlib, re, sys
text = pathlib.Path('doc/embedded-wasm.md').read_text()
out = pathlib.Path(sys.argv[1])
names = []
for m in re.finditer(r'^```\w+ (\S+)\n(.*?)^```$', text, re.S | re.M):
    path = out / m.group(1)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(m.group(2))
    names.append(m.group(1))
want = ['Cargo.toml', 'memory.x', '.cargo/config.toml', 'src/main.rs']
assert names == want, names
print('extracted', ' '.join(names))
PY
rustup target add thumbv7em-none-eabihf
cd "$dir"
cargo build --release --config "patch.crates-io.phong.path = \"$root\""
ls -l target/thumbv7em-none-eabihf/release/lamp
