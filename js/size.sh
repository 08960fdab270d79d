#!/usr/bin/env bash
# What makes up the package's .wasm: the same build as build.sh (release, simd128) but not
# stripped, into target/names/, then `twiggy top` over it, the functions grouped by name
# without their hash (the monomorphised copies of a loop, one per model and tier, are one row), debug sections left out.
# FULL=1 measures the full build (every tier), as build.sh does. Needs twiggy (`cargo install twiggy --locked`).
set -euo pipefail
cd "$(dirname "$0")"
features=()
if [ "${FULL:-0}" = 1 ]; then features=(--features full); fi
CARGO_PROFILE_RELEASE_STRIP=false RUSTFLAGS="-C target-feature=+simd128" \
  cargo build --quiet --release --locked --target wasm32-unknown-unknown --lib --target-dir target/names "${features[@]}"
twiggy top -n 100000 -f csv target/names/wasm32-unknown-unknown/release/phong_js.wasm |
  python3 -c '
import collections, csv, re, sys
groups = collections.defaultdict(lambda: [0, 0])
total = 0
for row in csv.DictReader(sys.stdin):
    name, size = row["Name"], int(row["ShallowSize"])
    if name.startswith(("custom section", "Σ", "...")) or "subsection" in name:
        continue
    key = re.sub(r"<.*", "<…>", re.sub(r"::h[0-9a-f]{16}$", "", name))
    key = re.sub(r"core\[[0-9a-f]+\]", "core", key)
    groups[key][0] += size
    groups[key][1] += 1
    total += size
print(f"code and data, not stripped, without debug sections: {total} bytes")
print("| item | copies | bytes | share |")
print("|---|---:|---:|---:|")
for key, (size, n) in sorted(groups.items(), key=lambda g: -g[1][0])[:8]:
    print(f"| `{key}` | {n} | {size} | {100 * size / total:.1f} % |")
'
