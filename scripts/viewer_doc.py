#!/usr/bin/python3
"""Writes docs/viewer-performance.md from the viewer benchmark's runs: one table per device.

usage: scripts/viewer_doc.py [RUN.json ...] [-o docs/viewer-performance.md | -o -]

Each RUN.json is what scripts/viewer_report.py --keep leaves in docs/viewer/ (the frames log
of `voltra view` with the machine, the load and the date of the run). Without arguments it
reads docs/viewer/*.json; one file per device and CPU, so each table is that machine's latest
run. `-o -` prints the page to stdout.

Debian's /usr/bin/python3 only; no third-party modules.
"""
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True  # no __pycache__ in scripts/ from the import below
import performance_doc  # noqa: E402  (page_tool, write_page)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "viewer")
DEFAULT_OUTPUT = os.path.join(ROOT, "docs", "viewer-performance.md")

# The viewer's targets (docs/viewer.md): at least this many frames per second while
# orbiting, and the full-quality frame shown within this long after the last input.
TARGET_FRAMES_PER_SECOND = 10.0
TARGET_FULL_QUALITY_MS = 1000.0
STAGES = ("interactive", "full", "refining")


def stage_figures(log):
    """{stage: (frames, sizes, median render ms, median frame-to-frame ms)} of a frames log."""
    out = {}
    for stage in STAGES:
        rows = [f for f in log["frames"] if f["stage"] == stage]
        if rows:
            sizes = sorted({(f["width"], f["height"]) for f in rows})
            out[stage] = (len(rows), sizes, statistics.median(f["render_ms"] for f in rows),
                          statistics.median(f["frame_ms"] for f in rows))
    return out


def summary(log):
    """The figures of one frames log as lines of text (what scripts/view_bench.sh prints)."""
    lines = [f"device: {log['device']}"]
    for stage, (count, sizes, render_ms, frame_ms) in stage_figures(log).items():
        lines.append(f"{stage}: {count} frames at {sizes}; render ms median {render_ms:.1f}, "
                     f"frame ms median {frame_ms:.1f} ({1000 / frame_ms:.1f}/s)")
    lines.append(f"full quality after the last input (ms): {[round(ms) for ms in log['full_quality_after_input_ms']]}")
    return "\n".join(lines)


def sizes_text(sizes):
    return ", ".join(f"{w}²" if w == h else f"{w}×{h}" for w, h in sizes)


def run_table(run):
    log = run["frames_log"]
    machine = run["machine"]
    loads = list(run.get("load_average_1min", {}).values())
    busy = ""
    if loads and max(loads) > machine.get("logical_cores", 0):
        busy = " (more work than cores: other processes took much of the time)"
    build = run["voltra"]
    lines = ["| | |", "|---|---|",
             f"| CPU | {machine['cpu']}, {machine['logical_cores']} logical cores |",
             f"| kernel | {machine['kernel']} |",
             f"| Vulkan device | {log['device']} |",
             f"| voltra | commit {build['commit']}{' with uncommitted changes' if build.get('dirty') else ''}; "
             f"{build.get('build_type') or 'unknown'} build, validation {'on' if build.get('validation') else 'off'} |",
             f"| window | {run['window'][0]} × {run['window'][1]}, frame-time budget {log['budget_ms']:g} ms |"]
    if loads:
        lines.append(f"| load average (1 min) | {min(loads):.2f} to {max(loads):.2f}{busy} |")
    lines.append(f"| date (UTC) | {run['date_utc']} |")
    lines.append("")
    lines.append("| stage | frames | sizes | render ms (median) | frame to frame ms (median) | frames/s |")
    lines.append("|---|---:|---|---:|---:|---:|")
    figures = stage_figures(log)
    for stage, (count, sizes, render_ms, frame_ms) in figures.items():
        lines.append(f"| {stage} | {count} | {sizes_text(sizes)} | {render_ms:.1f} | {frame_ms:.1f} | "
                     f"{1000 / frame_ms:.1f} |")
    lines.append("")
    verdict = []
    if "interactive" in figures:
        rate = 1000 / figures["interactive"][3]
        met = "met" if rate >= TARGET_FRAMES_PER_SECOND else "not met"
        verdict.append(f"- orbiting: {rate:.1f} frames/s against {TARGET_FRAMES_PER_SECOND:g} ({met}).")
    still = log["full_quality_after_input_ms"]
    if still:
        worst = max(still)
        met = "met" if worst <= TARGET_FULL_QUALITY_MS else "not met"
        shown = ", ".join(f"{ms / 1000:.2f} s" for ms in still)
        verdict.append(f"- full quality shown {shown} after the last input of each move, against "
                       f"{TARGET_FULL_QUALITY_MS / 1000:g} s ({met}).")
    return "\n".join(lines + verdict)


def page(runs, output_dir):
    sources = ", ".join(f"[`{os.path.relpath(r['path'], output_dir)}`]({os.path.relpath(r['path'], output_dir)})"
                        for r in runs)
    out = [f"""# Viewer performance

Written by `scripts/viewer_doc.py` from {sources} (made by `scripts/viewer_report.py`, which
`scripts/view_bench.sh --report` runs); rerun rather than edit. What the viewer does to stay
responsive is in [viewer.md](viewer.md#responsive-on-a-cpu).

## What is measured

`voltra view` on the workload of `../shared/bench` (256³ uint8, orthographic, shaded
Blinn-Phong, step 0.5, early termination 0.999) in a window under Xvfb, replaying `still`
(every resolution level built), 60 frames of 2° of azimuth, `still`, 10 idle frames, 30
frames of 2° of elevation, `still`. The frames log (`--frames-log`) is the source of every
figure: **render ms** is the wall time of the renderer's frame, **frame to frame** the time
between frames shown (render, rounding, upload, blit, UI and present), and **full quality
shown** the time from the last input of a move to the first full-resolution frame on screen.
"""]
    for run in runs:
        out.append(f"## {run['frames_log']['device'].split(' (')[0]} on {run['machine']['cpu']}\n")
        out.append(run_table(run) + "\n")
    out.append("""## Reproducing

```
scripts/view_bench.sh             # run and print the figures
scripts/view_bench.sh --report    # run, keep the run in docs/viewer/ and rewrite this page
scripts/viewer_doc.py             # this page again from docs/viewer/*.json
```

The machines are shared virtual machines: other work on the two cores slows the renderer,
and the refinement policy answers by dropping to coarser levels, so compare the load column
before the frame rates.
""")
    return "\n".join(out)


def load_run(path):
    with open(path) as f:
        run = json.load(f)
    if "frames_log" not in run or "machine" not in run:
        sys.exit(f"viewer_doc: {path} is not a run of scripts/viewer_report.py --keep")
    run["path"] = os.path.abspath(path)
    return run


def main():
    performance_doc.page_tool("viewer_doc", __doc__.split("\n")[0], DATA, DEFAULT_OUTPUT, load_run, page)


if __name__ == "__main__":
    main()
