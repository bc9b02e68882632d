#!/usr/bin/env python3
"""Prints the README's benchmark table (markdown) from the JSON files `voltra bench -o` writes.

usage: scripts/bench_table.py bench.json [more.json ...]

With several runs of the same benchmark, each cell is the smallest over the runs (on a
shared machine bursts of other work inflate some runs, never deflate them) and the
median column also gives the largest, so the spread stays visible.
"""
import json
import sys


def main():
    paths = sys.argv[1:] or ["bench.json"]
    runs = []
    for path in paths:
        with open(path) as f:
            runs.append(json.load(f))
    print(f"Device: {runs[0]['device']}; {len(runs)} run(s).\n")
    spread = len(runs) > 1
    print("| configuration | atlas | slots | skipping | step | median ms" + (" (largest)" if spread else "")
          + " | first frame ms | upload ms | M samples | M samples/s |")
    print("|---|---|---|---|---:|---:|---:|---:|---:|---:|")
    for i, first in enumerate(runs[0]["results"]):
        rows = [run["results"][i] for run in runs]
        if any(r["configuration"] != first["configuration"] or r["step"] != first["step"]
               or r["empty_space_skipping"] != first["empty_space_skipping"]
               or r.get("value_atlas") != first.get("value_atlas")
               or r.get("atlas_slots") != first.get("atlas_slots") for r in rows):
            sys.exit("bench_table: the runs do not hold the same configurations")
        median = min(r["median_gpu_ms"] for r in rows)
        largest = max(r["median_gpu_ms"] for r in rows)
        first_ms = min(r["first_frame_ms"] for r in rows)
        upload = min(r["upload_ms"] for r in rows)
        median_text = f"{median:.0f} ({largest:.0f})" if spread else f"{median:.0f}"
        slots = "volume" if first.get("atlas_slots") == "whole_volume" else "bricks"
        print(f"| {first['configuration']} | {first.get('value_atlas', 'voxels')} | {slots} "
              f"| {'on' if first['empty_space_skipping'] else 'off'} | {first['step']:g} "
              f"| {median_text} | {first_ms:.0f} | {upload:.0f} "
              f"| {first['samples'] * 1e-6:.1f} | {first['samples'] * 1e-3 / median:.0f} |")


if __name__ == "__main__":
    main()
