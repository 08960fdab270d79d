#!/usr/bin/env python3
"""The tables of `tools/frame_report.sh`: the frame loops' times on the default target and
natively (medians over alternating runs of `examples/frame_rounds.rs`, each run's best of its
rounds), their instructions per pixel (callgrind, SSE2 and AVX2), and the batch goals judged
on them.

    python3 tools/frame_report.py DIR REPS

DIR holds `default` and `native` (the runs' output, appended) and `sse2` and `avx2`
(`tools/instr_per_pixel.sh`'s tables).
"""
import os
import statistics
import sys

root, reps = sys.argv[1], sys.argv[2]


def runs(path):
    """{size: {loop: {column: [value per run]}}} from frame_rounds' tables."""
    t, size = {}, None
    for line in open(path):
        line = line.strip()
        if line.startswith("frame/"):
            size = line.split()[0].split("/")[1]
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if size is None or len(cells) != 4:
            continue
        try:
            ns = float(cells[1])
        except ValueError:
            continue
        row = t.setdefault(size, {}).setdefault(cells[0], {"ns": [], "roof": [], "glam": []})
        row["ns"].append(ns)
        row["roof"].append(float(cells[2]))
        if cells[3] != "-":
            row["glam"].append(float(cells[3]))
    return t


def counts(path):
    """{loop: instructions per pixel} from instr_per_pixel.sh's table."""
    c = {}
    for line in open(path):
        cells = [x.strip() for x in line.strip().strip("|").split("|")]
        if len(cells) == 2:
            try:
                c[cells[0]] = float(cells[1])
            except ValueError:
                pass
    return c


times = {k: runs(os.path.join(root, k)) for k in ("default", "native")}
instr = {k: counts(os.path.join(root, k)) for k in ("sse2", "avx2")}
SMALL, BIG = "1024x1024", "3840x2160"
# The two builds: the name of their runs' file and of their rows in the goals.
TARGETS = (("default", "default target"), ("native", "native"))


def med(target, size, loop, col="ns"):
    v = times[target].get(size, {}).get(loop, {}).get(col, [])
    return statistics.median(v) if v else float("nan")


def ratio(target, size, a, b):
    """The median over runs of a's time over b's, each run's pair from that run."""
    x = times[target].get(size, {})
    if a not in x or b not in x:
        return float("nan")
    return statistics.median(p / q for p, q in zip(x[a]["ns"], x[b]["ns"]))


def fmt(x, nd=2):
    return "–" if x != x else f"{x:.{nd}f}"


for size in (SMALL, BIG):
    loops = list(times["default"].get(size, {}))
    if not loops:
        continue
    small = size == SMALL
    print(f"frame/{size}: ns per pixel (median of {reps} alternating runs, each the best of its "
          "rounds), × the roof and the glam loop's time / this loop's (medians of each run's "
          "ratio)" + (", instructions per pixel (callgrind, one pass)" if small else "") + "\n")
    head = "| loop | SSE2 ns/px | × roof | glam / this |"
    rule = "|---|---:|---:|---:|"
    if small:
        head += " SSE2 instr/px |"
        rule += "---:|"
    head += " native ns/px | × roof | glam / this |"
    rule += "---:|---:|---:|"
    if small:
        head += " AVX2 instr/px |"
        rule += "---:|"
    print(head)
    print(rule)
    for loop in loops:
        cells = [loop]
        for target, count in (("default", "sse2"), ("native", "avx2")):
            cells += [
                fmt(med(target, size, loop)),
                fmt(med(target, size, loop, "roof")),
                fmt(med(target, size, loop, "glam")),
            ]
            if small:
                cells.append(fmt(instr[count].get(loop, float("nan")), 1))
        print("| " + " | ".join(cells) + " |")
    print()


def judge(ok):
    return "met" if ok else "missed"


rows = []


def goal(text, target, measured, ok):
    rows.append((text, target, measured, judge(ok)))


for target, name in TARGETS:
    limit = 2.5 if target == "default" else 1.5
    r = [med(target, s, "soa-dir-fast", "roof") for s in (SMALL, BIG)]
    goal(f"directional SoA, fast: ≤ {limit}× the roof", name,
         f"{fmt(r[0])}× at 1024², {fmt(r[1])}× at 3840×2160", max(r) <= limit)
for target, name in TARGETS:
    parts, worst = [], 0.0
    for aos, soa in (("aos-dir-fast", "soa-dir-fast"), ("aos-dir-default", "soa-dir-default"),
                     ("aos-point-fast", "soa-point-fast")):
        q = ratio(target, SMALL, aos, soa)
        worst = max(worst, q)
        parts.append(f"{aos.replace('aos-', '')} {fmt(q)}×")
    goal("AoS within 1.3× of SoA (1024²)", name, ", ".join(parts), worst <= 1.3)
g = [med("default", s, "soa-point-fast", "glam") for s in (SMALL, BIG)]
goal("one point light, SoA, fast: ≥ 1.7× faster than the glam loop", "default target",
     f"{fmt(g[0])}× at 1024², {fmt(g[1])}× at 3840×2160", min(g) >= 1.7)
t = [med("native", s, "soa-point-fast") for s in (SMALL, BIG)]
goal("the same: ≤ 4 ns/px", "native", f"{fmt(t[0])} ns/px at 1024², {fmt(t[1])} at 3840×2160",
     max(t) <= 4.0)
for target, name in TARGETS:
    parts, worst = [], float("inf")
    for loop in ("soa-dir-default", "aos-dir-default", "soa-point-default"):
        x = med(target, SMALL, loop, "glam")
        worst = min(worst, x)
        parts.append(f"{loop} {fmt(x)}×")
    goal("the default tier's buffers ≥ 1.5× faster than glam + `f32::powf` (1024²)", name,
         ", ".join(parts), worst >= 1.5)
parts = []
for target, _ in TARGETS:
    q = [ratio(target, SMALL, f"{one}-4", one) for one in ("scalar-dir-fast", "scalar-point-fast")]
    parts.append(f"time ({target}) {fmt(q[0])}× for suns, {fmt(q[1])}× for point lights")
i = [instr["sse2"].get(f"{one}-4", float("nan")) / instr["sse2"].get(one, float("nan"))
     for one in ("scalar-dir-fast", "scalar-point-fast")]
parts.insert(0, f"instructions (SSE2) {fmt(i[0])}× for suns, {fmt(i[1])}× for point lights")
goal("4 lights through the scalar sums (`shade_directional`, `shade_point`) cost at most 4× "
     "one (judged on instructions)", "both", "; ".join(parts), max(i) <= 4.0)
for target, name in TARGETS:
    parts, ok = [], True
    for loop in ("soa-dir-fast", "soa-point-fast"):
        q = med(target, BIG, loop) / med(target, SMALL, loop)
        ok &= q <= 1.1
        parts.append(f"{loop} 3840×2160 / 1024² {fmt(q)}")
    for one in ("soa-dir-fast", "soa-point-fast"):
        q = ratio(target, SMALL, f"{one}-16", one) / 16
        ok &= q <= 1.1
        parts.append(f"{one}-16 / (16 × {one}) {fmt(q)}")
    goal("cost per pixel flat in the frame's size and the lights (within 10 %)", name,
         "; ".join(parts), ok)

print("| goal | build | measured | |")
print("|---|---|---|---|")
for r in rows:
    print("| " + " | ".join(r) + " |")
