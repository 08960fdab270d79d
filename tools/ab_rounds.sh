#!/usr/bin/env bash
# Times the frame loops of two commits against each other: `examples/frame_rounds.rs` built at
# BASE (in a worktree under target/) and at the working tree, run alternately REPS times (8
# interleaved rounds each, best round kept), so that a change of the machine's speed during the
# run slows both sides alike. Prints, per loop matching PATTERN, the least and the median ns per
# pixel of each side, and the median of the glam point loop's time over the loop's, per run.
#
#   bash tools/ab_rounds.sh 34041eb                       # 6 runs each, every loop
#   bash tools/ab_rounds.sh 34041eb 6 'glam-point|soa-point'
#   RUSTFLAGS="-C target-cpu=native" bash tools/ab_rounds.sh 34041eb
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:?usage: tools/ab_rounds.sh BASE [REPS] [PATTERN]}
reps=${2:-6}
pattern=${3:-.}
tree=target/ab-base
rm -rf "$tree"
git worktree prune
git worktree add --detach -q "$tree" "$base"
trap 'git worktree remove --force "$tree"' EXIT
(cd "$tree" && CARGO_TARGET_DIR=../ab-base-build cargo build -q --release --example frame_rounds)
CARGO_TARGET_DIR=target/ab-head cargo build -q --release --example frame_rounds
old=target/ab-base-build/release/examples/frame_rounds
new=target/ab-head/release/examples/frame_rounds
out=$(mktemp -d)
for _ in $(seq "$reps"); do
  "$old" 8 >>"$out/base"
  "$new" 8 >>"$out/head"
done
python3 - "$out/base" "$out/head" "$pattern" "$base" <<'PY'
import re, statistics, sys
def runs(path):
    """Per loop, its ns/px in each run (rows `| loop | ns/px | ... |`)."""
    t = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) >= 2:
            try:
                x = float(cells[1])
            except ValueError:
                continue
            t.setdefault(cells[0], []).append(x)
    return t
base, head = runs(sys.argv[1]), runs(sys.argv[2])
pat = re.compile(sys.argv[3])
print(f"| loop | {sys.argv[4]} least | median | working tree least | median | glam-point / loop, {sys.argv[4]} | working tree |")
print("|---|---:|---:|---:|---:|---:|---:|")
for name in base:
    if not pat.search(name) or name not in head:
        continue
    a, b = base[name], head[name]
    ga, gb = base.get("glam-point"), head.get("glam-point")
    ra = statistics.median(g / x for g, x in zip(ga, a)) if ga else float("nan")
    rb = statistics.median(g / x for g, x in zip(gb, b)) if gb else float("nan")
    print(f"| {name} | {min(a):.2f} | {statistics.median(a):.2f} | {min(b):.2f} | "
          f"{statistics.median(b):.2f} | {ra:.3f} | {rb:.3f} |")
PY
rm -rf "$out"
