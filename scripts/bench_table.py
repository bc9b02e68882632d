#!/usr/bin/env python3
"""Prints the README's benchmark table (markdown) from the JSON `voltra bench -o` writes.

usage: scripts/bench_table.py [bench.json]
"""
import json
import sys


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "bench.json"
    with open(path) as f:
        bench = json.load(f)
    print(f"Device: {bench['device']}.\n")
    print("| configuration | skipping | step | median ms | first frame ms | upload ms | M samples | M samples/s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in bench["results"]:
        print(f"| {r['configuration']} | {'on' if r['empty_space_skipping'] else 'off'} | {r['step']:g} "
              f"| {r['median_gpu_ms']:.0f} | {r['first_frame_ms']:.0f} | {r['upload_ms']:.0f} "
              f"| {r['samples'] * 1e-6:.1f} | {r['msamples_per_s']:.0f} |")


if __name__ == "__main__":
    main()
