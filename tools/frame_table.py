#!/usr/bin/env python3
"""ns per pixel of the last `cargo bench -p phong-bench --bench frame` run, from criterion's JSON files, with
each loop's ratio to the roof and to the glam hand loop of its light kind (the same run).

    python3 tools/frame_table.py                     # target/criterion
    python3 tools/frame_table.py target/native/criterion
"""
import glob
import json
import os
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "target/criterion"
# Table order: the order of `loops()` in bench/benches/frame/mod.rs.
here = os.path.dirname(os.path.abspath(__file__))
src = open(os.path.join(here, "..", "bench", "benches", "frame", "mod.rs")).read()
order = [line.split('"')[1] for line in src.splitlines() if line.strip().startswith('("')]
groups = {}
for meta_path in glob.glob(os.path.join(root, "**", "new", "benchmark.json"), recursive=True):
    meta = json.load(open(meta_path))
    if not meta["group_id"].startswith("frame/"):
        continue
    est = json.load(open(os.path.join(os.path.dirname(meta_path), "estimates.json")))
    pixels = meta["throughput"]["Elements"]
    groups.setdefault(meta["group_id"], {})[meta["function_id"]] = (
        est["median"]["point_estimate"] / pixels
    )

for group in sorted(groups, key=lambda g: int(g.split("/")[1].split("x")[0])):
    rows = groups[group]
    roof = rows.get("roof")
    print(f"{group} (median of criterion's samples)\n")
    print("| loop | ns/px | / roof | glam loop / this |")
    print("|---|---:|---:|---:|")
    for name, ns in sorted(rows.items(), key=lambda kv: order.index(kv[0]) if kv[0] in order else 99):
        glam = rows.get("glam-point" if "point" in name else "glam-dir")
        r = f"{ns / roof:.2f}" if roof else "-"
        g = f"{glam / ns:.2f}" if glam and not name.startswith(("glam", "roof")) else "-"
        print(f"| {name} | {ns:.2f} | {r} | {g} |")
    print()
