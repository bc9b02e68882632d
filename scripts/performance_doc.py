#!/usr/bin/python3
"""Writes docs/performance.md from benchmark runs: one table per device.

usage: scripts/performance_doc.py [RUN.json ...] [-o docs/performance.md | -o -]

Each RUN.json is either what scripts/performance_report.py keeps in docs/performance/
(the `voltra bench` results with the machine, the date and the VTK peers measured in the
same run) or a plain `voltra bench -o bench.json` file (then the machine and the date are
not known and the page says so). Without arguments it reads docs/performance/*.json.

Runs are grouped by Vulkan device and CPU, one table per group. Within a group, several
runs of the same configuration give the smallest value of each cell, and the median column
adds the largest median in parentheses: on a shared machine bursts of other work only ever
add time, so the smallest is the closest to the renderer's own cost and the spread says how
noisy the runs were. `-o -` prints the page to stdout.

Debian's /usr/bin/python3 only; no third-party modules.
"""
import argparse
import datetime
import glob
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "performance")
DEFAULT_OUTPUT = os.path.join(ROOT, "docs", "performance.md")

# What voltra aims at on this workload, at step 0.5 with skipping on (the default scene):
# twice as fast as VTK's CPU raycaster as quoted in ../shared/bench/workload.md, and a
# shaded first frame under a second.
TARGETS = {"composite unshaded": 130.0, "composite shaded": 300.0}
FIRST_FRAME_TARGET_MS = 1000.0
# The graphics rows' targets on this machine kind: a million 4-pixel splats at 512^2 and 2048
# lines of 32 segments (the splat and line passes alone).
GRAPHICS_TARGETS = {"1M flat splats, 4 px": ("splats_ms", 450.0), "2048 lines x 32": ("lines_ms", 40.0)}


def load_run(path):
    with open(path) as f:
        data = json.load(f)
    if "bench" in data:  # written by performance_report.py
        run = dict(data)
    else:  # a plain `voltra bench -o` file
        run = {"bench": data}
        run["date_utc"] = datetime.datetime.fromtimestamp(os.path.getmtime(path), datetime.timezone.utc).strftime(
            "%Y-%m-%dT%H:%M:%SZ") + " (the file's date: the bench does not record one)"
    if "results" not in run["bench"] or "device" not in run["bench"]:
        sys.exit(f"performance_doc: {path} holds no `voltra bench` results")
    run["path"] = path
    return run


def row_key(result):
    return (result["configuration"], result["step"], result["empty_space_skipping"], result.get("value_atlas", "voxels"),
            result.get("atlas_slots", "per_brick"))


def peer_points(run):
    """{(configuration, step): {renderer: ms}} from the peers measured in the run."""
    out = {}
    for configuration, peers in run.get("peers", {}).items():
        for p in peers.get("points", []):
            step = float(p["setting"].split()[-1])
            out.setdefault((configuration, step), {})[p["renderer"]] = p["ms"]
    return out


def group_runs(runs):
    groups = {}
    for run in runs:
        key = (run["bench"]["device"], run.get("machine", {}).get("cpu", "not recorded"))
        groups.setdefault(key, []).append(run)
    return groups


def fmt_ms(ms):
    return f"{ms:.1f}" if ms < 100 else f"{ms:.0f}"


def span(values):
    lo, hi = min(values), max(values)
    return fmt_ms(lo) if len(values) == 1 or fmt_ms(lo) == fmt_ms(hi) else f"{fmt_ms(lo)} ({fmt_ms(hi)})"


def merged_rows(group):
    """Rows in the order of the first run that has them, each with the results of every run."""
    order, rows = [], {}
    for run in group:
        for result in run["bench"]["results"]:
            key = row_key(result)
            if key not in rows:
                order.append(key)
                rows[key] = []
            rows[key].append(result)
    return [(key, rows[key]) for key in order]


def peer_columns(group):
    names = []
    for run in group:
        for by_renderer in peer_points(run).values():
            for name in by_renderer:
                if name not in names:
                    names.append(name)
    return names


def table(group):
    peers = peer_columns(group)
    points = [peer_points(run) for run in group]
    header = "| configuration | atlas | slots | skipping | step | median ms | first frame ms | M samples |"
    rule = "|---|---|---|---|---:|---:|---:|---:|"
    for name in peers:
        header += f" {name.replace('VTK 9.1 ', 'VTK ').replace(' raycaster', '')} ms |"
        rule += "---:|"
    lines = [header, rule]
    for (configuration, step, skipping, atlas, slots), results in merged_rows(group):
        median = span([r["median_gpu_ms"] for r in results])
        first = fmt_ms(min(r["first_frame_ms"] for r in results))
        samples = min(r["samples"] for r in results) * 1e-6
        line = (f"| {configuration} | {atlas} | {'whole volume' if slots == 'whole_volume' else 'per brick'} "
                f"| {'on' if skipping else 'off'} | {step:g} | {median} | {first} | {samples:.1f} |")
        for name in peers:
            ms = [p[(configuration, float(step))][name] for p in points
                  if name in p.get((configuration, float(step)), {})]
            line += f" {span(ms) if ms else ''} |"
        lines.append(line)
    return "\n".join(lines)


def first_frame(results):
    """The smallest first frame, or blank for rows that share a renderer (the transition's t)."""
    values = [r["first_frame_ms"] for r in results if "first_frame_ms" in r]
    return fmt_ms(min(values)) if values else ""


# A 128^3 transition at 512^2: every frame, whatever t and delay, within this (the target).
TRANSITION_TARGET_MS = 300.0


def stacks(result):
    """The points drawn for stacks of splats at rest in the histogram, empty where none were."""
    count = result.get("splat_stacks", 0)
    return str(count) if count else ""


def graphics_table(group):
    """The graphics rows (splats, lines, hybrid), smallest over the runs."""
    order, rows = [], {}
    for run in group:
        for result in run["bench"].get("graphics", []):
            if "sequence" in result or "budget" in result:
                continue
            if result["configuration"] not in rows:
                order.append(result["configuration"])
                rows[result["configuration"]] = []
            rows[result["configuration"]].append(result)
    if not order:
        return ""
    lines = ["| configuration | render mode | median ms | splats ms | lines ms | raycast ms | splats | stack "
             "points | lines | first frame ms |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name in order:
        results = rows[name]
        def passes(key):
            values = [r["median_passes"].get(key) for r in results if key in r["median_passes"]]
            return span(values) if values else ""
        lines.append(f"| {name} | {results[0]['render_mode']} | {span([r['median_gpu_ms'] for r in results])} "
                     f"| {passes('splats_ms')} | {passes('lines_ms')} | {passes('raycast_ms')} "
                     f"| {results[0]['splats_drawn']} | {stacks(results[0])} | {results[0]['lines_drawn']} "
                     f"| {first_frame(results)} |")
    targets = []
    for name, (key, target) in GRAPHICS_TARGETS.items():
        values = [r["median_passes"].get(key) for r in rows.get(name, []) if key in r["median_passes"]]
        if values:
            targets.append(f"- {name}: {fmt_ms(min(values))} ms against {target:.0f} ms "
                           f"({'met' if min(values) <= target else 'not met'}).")
    parts = {n: min(r["median_gpu_ms"] for r in rows[n]) for n in ("128^3 raycast", "128^3 splats", "128^3 hybrid at x/2")
             if n in rows}
    if len(parts) == 3:
        both = parts["128^3 raycast"] + parts["128^3 splats"]
        targets.append(f"- the 128³ hybrid split in half: {fmt_ms(parts['128^3 hybrid at x/2'])} ms against its two parts' "
                       f"{fmt_ms(both)} ms ({'met' if parts['128^3 hybrid at x/2'] <= both else 'not met'}).")
    transition = {n: min(r["median_gpu_ms"] for r in rows[n]) for n in order if n.startswith("128^3 transition")}
    if transition:
        worst = max(transition, key=transition.get)
        over = [n for n, ms in transition.items() if ms > TRANSITION_TARGET_MS]
        targets.append(f"- the 128³ transition at t = 0, ¼, ½, 1: at most {fmt_ms(transition[worst])} ms ({worst}) "
                       f"against {TRANSITION_TARGET_MS:.0f} ms ({'met' if not over else 'not met in ' + str(len(over)) + ' of ' + str(len(transition)) + ' rows'}).")
    # Every t: the largest frame of the default sequences (16 t from 0 to 1, each frame drawn whole).
    largest = {}
    for run in group:
        for result in run["bench"].get("graphics", []):
            sequence = result.get("sequence")
            if sequence and sequence.get("arrived") == "arrived stacked":
                name = result["configuration"]
                largest[name] = min(largest.get(name, sequence["max_gpu_ms"]), sequence["max_gpu_ms"])
    if largest:
        frames = "; ".join(f"{fmt_ms(ms)} ms ({name})" for name, ms in largest.items())
        over = [n for n, ms in largest.items() if ms > TRANSITION_TARGET_MS]
        targets.append(f"- the 128³ transition at the sequences' 16 t, their largest frame: {frames} against "
                       f"{TRANSITION_TARGET_MS:.0f} ms ({'met' if not over else 'not met in ' + str(len(over)) + ' of ' + str(len(largest))}).")
    return "\n".join(lines) + ("\n\nAgainst the graphics targets:\n\n" + "\n".join(targets) if targets else "")


def sequence_table(group):
    """The fixed-camera sequences: mean and largest frame, arrived splats reused or all drawn."""
    rows = {}
    for run in group:
        for result in run["bench"].get("graphics", []):
            if "sequence" in result:
                rows.setdefault(result["configuration"], []).append(result["sequence"])
    if not rows:
        return ""
    lines = ["| sequence | mean ms per frame | largest frame ms | splats drawn | of them reused | stack points |",
             "|---|---:|---:|---:|---:|---:|"]
    for name, results in rows.items():
        lines.append(f"| {name} | {span([r['mean_gpu_ms'] for r in results])} "
                     f"| {span([r['max_gpu_ms'] for r in results])} | {results[0]['splats_drawn']} "
                     f"| {results[0]['splats_reused']} | {results[0].get('splat_stacks', 0)} |")
    return "\n".join(lines)


def budget_table(group):
    """The transition's frame in flight under splat budgets: time against error, per run."""
    rows = {}
    for run in group:
        for result in run["bench"].get("graphics", []):
            if "budget" in result:
                rows.setdefault(result["budget"]["budget"], []).append(result["budget"])
    if not rows:
        return ""
    lines = ["| splats.budget | splats drawn | of | median ms | RMSE (1/255) | max (1/255) |",
             "|---:|---:|---:|---:|---:|---:|"]
    for budget, results in sorted(rows.items(), reverse=True):
        lines.append(f"| {budget} | {results[0]['splats_drawn']} | {results[0]['all_splats']} "
                     f"| {span([r['median_gpu_ms'] for r in results])} "
                     f"| {span([255.0 * r['rmse'] for r in results])} | {span([255.0 * r['max_abs'] for r in results])} |")
    return "\n".join(lines)


def default_rows(group, configuration):
    """The rows of the default scene (step 0.5, skipping on, atlas and slots as `auto` chose)."""
    rows = [results for (c, step, skipping, atlas, slots), results in merged_rows(group)
            if c == configuration and step == 0.5 and skipping]
    return rows[0] if rows else None


def against_targets(group):
    out = []
    for configuration, target in TARGETS.items():
        results = default_rows(group, configuration)
        if not results:
            continue
        ms = min(r["median_gpu_ms"] for r in results)
        first = min(r["first_frame_ms"] for r in results)
        text = (f"{configuration}, step 0.5: {fmt_ms(ms)} ms per frame against {target:.0f} ms "
                f"({'met' if ms <= target else 'not met'}), first frame {first / 1000:.2f} s against "
                f"{FIRST_FRAME_TARGET_MS / 1000:.0f} s ({'met' if first <= FIRST_FRAME_TARGET_MS else 'not met'})")
        vtk = [p[(configuration, 0.5)][name] for run in group for p in [peer_points(run)]
               for name in p.get((configuration, 0.5), {}) if "FixedPoint" in name]
        if vtk:
            text += f"; VTK's FixedPoint raycaster took {fmt_ms(min(vtk))} ms here, {min(vtk) / ms:.1f}× voltra's time"
        out.append(f"- {text}.")
    return "\n".join(out)


def configurations_text(group):
    counts = sorted({len(run["bench"]["results"]) for run in group})
    quick = [run for run in group if run.get("quick")]
    by_step = {}
    for run in quick:
        for r in run["bench"]["results"]:
            names = by_step.setdefault(r["step"], [])
            if r["configuration"] not in names:
                names.append(r["configuration"])
    frames = sorted({len(r.get("frames_gpu_ms", [])) for run in group for r in run["bench"]["results"]})
    text = (f"{len(group)} run{'s' if len(group) > 1 else ''} of " + " and ".join(str(c) for c in counts)
            + " configuration" + ("s" if counts != [1] else ""))
    if quick:
        which = "; ".join(", ".join(names[:-1]) + (" and " if len(names) > 1 else "") + names[-1] + f" at step {step:g}"
                          for step, names in by_step.items())
        text += (f" (`voltra bench --quick`: {which}, skipping on, atlas and slots as `auto` chooses; the full "
                 f"bench adds steps 1 and 0.25, skipping off and forced layouts)")
    elif all(run.get("quick") is False for run in group):
        text += " (the full `voltra bench`)"
    if frames and frames[0] > 1:
        text += f"; {'/'.join(str(f) for f in frames)} frames each, the median over frames 2–{frames[-1]}"
    return text


def machine_table(group):
    first = group[0]
    machine = first.get("machine", {})
    lines = ["| | |", "|---|---|"]
    cpu = machine.get("cpu", "not recorded (a plain bench.json)")
    if "logical_cores" in machine:
        cpu += f", {machine['logical_cores']} logical cores"
    lines.append(f"| CPU | {cpu} |")
    if machine.get("cpu_vector_flags"):
        lines.append(f"| CPU vector extensions | {' '.join(machine['cpu_vector_flags'])} |")
    if "kernel" in machine:
        lines.append(f"| kernel | {machine['kernel']} |")
    lines.append(f"| Vulkan device | {first['bench']['device']} |")
    builds = sorted({run["voltra"]["commit"] + (" with uncommitted changes" if run["voltra"].get("dirty") else "")
                     for run in group if "voltra" in run})
    if builds:
        build_type = first["voltra"].get("build_type") or "unknown"
        validation = "on" if first["voltra"].get("validation") else "off"
        lines.append(f"| voltra | commit {', '.join(builds)}; {build_type} build, validation {validation} |")
    lines.append(f"| volume | {first['bench'].get('volume', 'not recorded')} |")
    lines.append(f"| runs | {configurations_text(group)} |")
    loads = [v for run in group for v in run.get("load_average_1min", {}).values()]
    if loads:
        busy = ""
        if machine.get("logical_cores") and max(loads) > machine["logical_cores"]:
            busy = (f": more work than the {machine['logical_cores']} cores, so other processes took much of the "
                    f"time and these times are inflated")
        lines.append(f"| load average (1 min) | {min(loads):.2f} to {max(loads):.2f} during the run"
                     f"{'s' if len(group) > 1 else ''}{busy} |")
    peers = [(name, p) for run in group for name, p in run.get("peers", {}).items()]
    if peers:
        _, p = peers[0]
        lines.append(f"| peers | VTK {p.get('vtk', '?')} (Debian's python3-vtk9) by `scripts/peers_vtk.py` in the same "
                     f"run, OpenGL renderer {p.get('opengl_renderer', 'unknown')} |")
    else:
        lines.append("| peers | none measured in this run |")
    dates = sorted(run.get("date_utc", "not recorded") for run in group)
    lines.append(f"| date (UTC) | {', '.join(dates)} |")
    return "\n".join(lines)


def relative(path, start):
    return os.path.relpath(os.path.abspath(path), start)


def page(runs, output_dir):
    sources = ", ".join(f"[`{relative(r['path'], output_dir)}`]({relative(r['path'], output_dir)})" for r in runs)
    out = [f"""# Performance

Written by `scripts/performance_doc.py` from {sources} (made by `scripts/performance_report.py`,
which `scripts/bench.sh --report` runs); rerun rather than edit. How the renderer got its
shape, with the measurements behind each choice, is in [rendering.md](rendering.md); error
against time is in [accuracy.md](accuracy.md).

## What is measured

The workload of `../shared/bench/workload.md`: a 256³ uint8 volume (Gaussian blobs inside a
spherical shell, written by `../shared/bench/make_volume.py`), a 512×512 orthographic view from
azimuth 30° and elevation 20°, trilinear, opacity per voxel length, early termination at 0.99,
and for the shaded rows a Blinn-Phong headlight (ka 0.2, kd 0.7, ks 0.3, shininess 10, stored
gradients). Each configuration is a fresh `Renderer` on the loaded volume.

- **median ms**: GPU time of the raycast from timestamp queries, the median over all frames but
  the first of an orbit of 1° of azimuth per frame. With several runs, the smallest median,
  and the largest in parentheses.
- **first frame ms**: wall time from creating the renderer (bricking, gradients, empty-space
  plan, upload, pipeline warm-up) to the first image read back; reading the file is not in it.
- **M samples**: the samples rays actually took in the second frame (skipping and early
  termination leave the rest out).
- **atlas**: what a texel of the value atlas holds, `corners` (the eight voxels of a cell) or
  `voxels`; **slots**: `whole volume` (one atlas slot) or `per brick`. The rows without a forced
  layout show what `value_atlas` and `atlas_slots` `auto` chose; see
  [rendering.md](rendering.md#the-atlas).
- **VTK FixedPoint ms**: VTK's `vtkFixedPointVolumeRayCastMapper` on the same volume, transfer
  function, view and sample distance, rendered by `scripts/peers_vtk.py` under Xvfb in the
  same run: wall clock of `Render()` and `glFinish`, median of its frames but the first, with
  a fixed camera (no orbit). It has one row per configuration and step; voltra's layout
  variants of that row share it.
"""]
    for (device, cpu), group in group_runs(runs).items():
        name = device.split(" (")[0]
        out.append(f"## {name} on {cpu}\n" if cpu != "not recorded" else f"## {name} (CPU not recorded)\n")
        out.append(machine_table(group) + "\n")
        if all(run.get("quick") for run in group):
            out.append("A quick run (`--quick`): a check of the pipeline on a few configurations, not the full "
                       "benchmark; `scripts/bench.sh --report` measures them all.\n")
        out.append(table(group) + "\n")
        graphics = graphics_table(group)
        if graphics:
            out.append("The graphics rows (`voltra bench`'s second table): splats, lines and the hybrid, GPU time "
                       "per pass (median over frames but the first, fixed camera):\n")
            out.append(graphics + "\n")
        sequences = sequence_table(group)
        if sequences:
            out.append("The transition as `voltra animate` renders it: frames from t = 0 to 1 with a fixed camera, "
                       "the arrived splats drawn as stacks (the default, as in the rows above), one by one into an "
                       "image kept between frames (`splats.stacks` false) or one by one every frame (both keys "
                       "false) ([transitions.md](transitions.md#drawing-a-transition), \"Stacks of splats at rest "
                       "in the histogram\" and \"Arrived splats reused\"):\n")
            out.append(sequences + "\n")
        budgets = budget_table(group)
        if budgets:
            out.append("The frame without delay at t = ½ (every animated voxel in flight) under a splat budget, an "
                       "approximation ([transitions.md](transitions.md#drawing-a-transition), \"A splat budget\"): "
                       "its time, and the error of its RGB against the same frame with every splat:\n")
            out.append(budgets + "\n")
        targets = against_targets(group)
        if targets:
            out.append("Against voltra's targets on this workload (twice as fast as VTK's CPU raycaster as quoted "
                       "in `workload.md`: 130 ms unshaded, 300 ms shaded, a first frame under 1 s):\n")
            out.append(targets + "\n")
    out.append("""## Reading the numbers

The machines are shared virtual machines: a burst of other work adds 10–40% to single frames,
so compare rows of one table (measured in one run, minutes apart) rather than tables of
different days, and ratios rather than milliseconds. `workload.md` quotes other renderers on
this workload and this kind of machine (VTK's GPU raycaster on llvmpipe, VTK's FixedPoint
raycaster, VolPack's shear-warp); those figures are not measured here. VolPack's shear-warp
takes 4–5 times fewer samples (one per slice); reaching its times needs fewer samples for the
same error, not faster ones: see the error-against-time fronts in [accuracy.md](accuracy.md).
Load times and peak memory per file format are in [io.md](io.md#load-time-and-memory).

Lavapipe's speed depends on the CPU more than VTK's does: a 2-vCPU Intel Xeon VM (AVX-512
capable, lavapipe building 256-bit code) runs voltra's frames about 1.6 times slower than the
2-vCPU AMD EPYC VM of `workload.md`, while VTK's CPU raycaster runs there as fast as on the
EPYC. Name the CPU with every lavapipe figure.

## Reproducing

```
scripts/bench.sh --report            # the full bench (about 10 minutes on 2 cores) and VTK
scripts/bench.sh --report --quick    # three configurations: a check of the pipeline
scripts/performance_doc.py           # this page again from docs/performance/*.json
```

`scripts/bench.sh` without `--report` runs `voltra bench` alone and leaves `bench.json`;
`scripts/performance_doc.py bench.json -o -` prints its table. A run on another device (an
NVIDIA GPU: `scripts/bench.sh --report --device NVIDIA`) adds its own file to
`docs/performance/` and its own table here.
""")
    return "\n".join(out)


def page_tool(tool, description, data, default_output, load, render):
    """A generated page's command line: run files (default: every JSON file in `data`) -> the page."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("runs", nargs="*", help=f"run files (default: {os.path.relpath(data)}/*.json)")
    parser.add_argument("-o", "--output", default=default_output, help="the page to write, or - for stdout")
    args = parser.parse_args()
    paths = args.runs or sorted(glob.glob(os.path.join(data, "*.json")))
    if not paths:
        sys.exit(f"{tool}: no runs given and none in {data}")
    runs = [load(p) for p in paths]
    output_dir = os.path.dirname(os.path.abspath(args.output)) if args.output != "-" else os.getcwd()
    write_page(render(runs, output_dir), args.output, tool)


def main():
    page_tool("performance_doc", __doc__.split("\n")[0], DATA, DEFAULT_OUTPUT, load_run, page)


def write_page(text, output, tool):
    """`text` to stdout for `-`, else to `output` through a temporary file (never half written)."""
    if output == "-":
        sys.stdout.write(text)
        return
    with open(output + ".partial", "w") as f:
        f.write(text)
    os.replace(output + ".partial", output)
    print(f"{tool}: wrote {output}", file=sys.stderr)


if __name__ == "__main__":
    main()
