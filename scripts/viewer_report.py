#!/usr/bin/python3
"""Runs the viewer's benchmark and prints its figures; with --keep also records the run and
rewrites docs/viewer-performance.md.

usage: scripts/viewer_report.py [--voltra build/apps/voltra/voltra] [--work DIR] [--keep] [--name NAME]
                                [-- VIEW ARGUMENTS ...]

`voltra view` opens the 256^3 workload of ../shared/bench (shaded, step 0.5) in a 768x768
window under xvfb-run and replays: `still` (every resolution level built), 60 frames of 2
degrees of azimuth, `still`, 10 idle frames, 30 frames of 2 degrees of elevation, `still`.
Its frames log (--frames-log) is the source of every figure. With --keep the log, the
machine (CPU, cores, kernel, load before and after), the date and the voltra commit go to
docs/viewer/NAME.json (NAME from the Vulkan device and the CPU) and scripts/viewer_doc.py
writes docs/viewer-performance.md from every file there. A benchmark, not a test: the
figures depend on the machine and its load. Arguments after `--` go to `voltra view`
(e.g. --budget-ms 60).

Needs the build (scripts/build.sh), xvfb and xauth (scripts/setup.sh installs them).
"""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "bench")
DATA = os.path.join(ROOT, "docs", "viewer")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.dont_write_bytecode = True  # no __pycache__ in scripts/ from the imports below
import performance_report  # noqa: E402  (the machine, the load, the commit and the build type)
import viewer_doc  # noqa: E402  (the figures of a frames log)

WINDOW = 768
EVENTS = [
    {"still": True},
    {"orbit": [2, 0], "frames": 60},
    {"still": True},
    {"idle": 10},
    {"orbit": [0, 2], "frames": 30},
    {"still": True},
]


def write_inputs(work, volume):
    with open(os.path.join(SHARED, "workload-256-shaded.json")) as f:
        scene = json.load(f)
    scene["volume"]["file"] = volume
    scene["image"]["width"] = scene["image"]["height"] = WINDOW
    paths = os.path.join(work, "view-scene.json"), os.path.join(work, "view-events.json")
    with open(paths[0], "w") as f:
        json.dump(scene, f, indent=1)
    with open(paths[1], "w") as f:
        json.dump({"events": EVENTS}, f, indent=1)
    return paths


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--voltra", default=os.path.join(ROOT, "build", "apps", "voltra", "voltra"))
    parser.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "voltra-bench"),
                        help="folder for the volume, the scene, the events and the frames log")
    parser.add_argument("--keep", action="store_true", help="record the run in docs/viewer/ and rewrite the page")
    parser.add_argument("--name", help="file name in docs/viewer/ (default: from the device and the CPU)")
    parser.add_argument("view_args", nargs="*", help="arguments for `voltra view`, after --")
    args = parser.parse_args()
    if not os.access(args.voltra, os.X_OK):
        sys.exit(f"viewer_report: no voltra binary at {args.voltra}; build first (scripts/build.sh) or pass --voltra")
    os.makedirs(args.work, exist_ok=True)
    volume = os.path.join(args.work, "vol256.raw")
    if not os.path.exists(volume):
        subprocess.run(["/usr/bin/python3", os.path.join(SHARED, "make_volume.py"), args.work], check=True,
                       stdout=subprocess.DEVNULL)
    scene, events = write_inputs(args.work, volume)
    frames_log = os.path.join(args.work, "view-frames.json")

    run = {"source": "scripts/viewer_report.py",
           "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "machine": performance_report.describe_machine(),
           "voltra": dict(performance_report.commit(), build_type=performance_report.build_type(args.voltra),
                          validation=False),
           "window": [WINDOW, WINDOW],
           "events": EVENTS,
           "load_average_1min": {"before": performance_report.load_average()}}
    command = ["xvfb-run", "-a", "-s", "-screen 0 1024x1024x24", args.voltra, "view", scene, "--script", events,
               "--frames-log", frames_log] + args.view_args
    print("viewer_report: $ " + " ".join(command), file=sys.stderr, flush=True)
    subprocess.run(command, check=True)
    run["load_average_1min"]["after"] = performance_report.load_average()
    run["view_command"] = ["voltra"] + command[command.index("view"):]
    with open(frames_log) as f:
        run["frames_log"] = json.load(f)
    print(viewer_doc.summary(run["frames_log"]))
    if not args.keep:
        return
    os.makedirs(DATA, exist_ok=True)
    name = args.name or performance_report.slug(run["frames_log"]["device"].split(" (")[0] + " " +
                                                run["machine"]["cpu"])
    path = os.path.join(DATA, name + ".json")
    with open(path + ".partial", "w") as f:
        json.dump(run, f, indent=1)
    os.replace(path + ".partial", path)
    print(f"viewer_report: wrote {path}", file=sys.stderr)
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "viewer_doc.py")], check=True)


if __name__ == "__main__":
    main()
