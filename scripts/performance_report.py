#!/usr/bin/python3
"""Runs the benchmark and its VTK peer on this machine and writes docs/performance.md.

usage: scripts/performance_report.py [--voltra build/apps/voltra/voltra] [--work DIR] [--quick]
                                     [--frames N] [--device NAME] [--passes N] [--no-peers] [--name NAME]

Steps, all in one run:
  1. ../shared/bench/make_volume.py writes vol256.raw into the work folder (kept there and
     reused: the same folder as scripts/bench.sh);
  2. `voltra bench --volume vol256.raw` measures every configuration (three with --quick) and
     writes bench.json, copied to the repository root as scripts/bench.sh leaves it;
  3. scripts/peers_vtk.py renders the workload unshaded and shaded with VTK's FixedPoint
     raycaster at each step the bench measured composite scenes at (under xvfb-run, as
     scripts/accuracy_report.py runs it);
  4. the results, the machine (CPU, cores, kernel, load), the date and the voltra commit go
     to docs/performance/NAME.json (NAME from the Vulkan device and the CPU: one file per
     machine, so a second device adds a table instead of replacing one), and
     scripts/performance_doc.py writes docs/performance.md from every file there.

Needs the build (scripts/build.sh) and, for the peer, python3-vtk9, xvfb and xauth, which
are installed with apt-get when missing (nothing in the test suite needs them).
"""
import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "bench")
DATA = os.path.join(ROOT, "docs", "performance")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.dont_write_bytecode = True  # no __pycache__ in scripts/ from the import below
import accuracy_report  # noqa: E402  (the VTK peers' packages and their run under xvfb-run)


def log(message):
    print(f"performance_report: {message}", file=sys.stderr, flush=True)


def load_average():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


# The CPU's vector extensions that decide lavapipe's code (and so its speed): Mesa builds
# 256-bit code where AVX2 is present, whatever AVX-512 the CPU also reports.
VECTOR_FLAGS = ("sse4_2", "avx", "avx2", "fma", "f16c", "avx512f", "avx512vl", "avx512bw")


def describe_machine():
    cpu, flags = "unknown", set()
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name") and cpu == "unknown":
                cpu = line.split(":", 1)[1].strip()
            elif line.startswith("flags") and not flags:
                flags = set(line.split(":", 1)[1].split())
    return {"cpu": cpu, "logical_cores": os.cpu_count(), "cpu_vector_flags": [f for f in VECTOR_FLAGS if f in flags],
            "kernel": f"{platform.system()} {platform.release()} {platform.machine()}"}


def build_type(voltra):
    """CMAKE_BUILD_TYPE of the build tree holding the binary, if it is one."""
    folder = os.path.dirname(os.path.abspath(voltra))
    while folder != os.path.dirname(folder):
        cache = os.path.join(folder, "CMakeCache.txt")
        if os.path.exists(cache):
            with open(cache) as f:
                for line in f:
                    if line.startswith("CMAKE_BUILD_TYPE:"):
                        return line.split("=", 1)[1].strip()
            return None
        folder = os.path.dirname(folder)
    return None


def commit():
    def git(*args):
        return subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True, text=True).stdout.strip()
    # Changes to the docs and scripts do not change the binary; anything else may.
    changed = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":!docs", ":!scripts", ":!*.md")
    return {"commit": git("rev-parse", "--short", "HEAD") or "unknown", "dirty": bool(changed)}


def slug(text):
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def write_peer_scenes(work, volume):
    with open(os.path.join(SHARED, "workload-256-shaded.json")) as f:
        scene = json.load(f)
    scene["volume"]["file"] = volume
    shaded = os.path.join(work, "workload-shaded.json")
    with open(shaded, "w") as f:
        json.dump(scene, f, indent=1)
    del scene["shading"]
    unshaded = os.path.join(work, "workload-unshaded.json")
    with open(unshaded, "w") as f:
        json.dump(scene, f, indent=1)
    return {"composite unshaded": unshaded, "composite shaded": shaded}


def run_peers(work, volume, steps, frames, passes):
    peers = {}
    for configuration, scene in write_peer_scenes(work, volume).items():
        out = os.path.join(work, "vtk-" + configuration.split()[-1])
        os.makedirs(out, exist_ok=True)
        accuracy_report.render_vtk(scene, out, frames, passes, "fixed", ",".join(f"{s:g}" for s in steps), "voltra")
        with open(os.path.join(out, "peers.json")) as f:
            measured = json.load(f)
        for p in measured["points"]:
            p.pop("image", None)  # the images stay in the work folder
        peers[configuration] = measured
    return peers


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--voltra", default=os.path.join(ROOT, "build", "apps", "voltra", "voltra"))
    parser.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "voltra-bench"),
                        help="folder for the volume, bench.json and the peers' images (default: $TMPDIR/voltra-bench)")
    parser.add_argument("--quick", action="store_true", help="three configurations: a check of the pipeline")
    parser.add_argument("--frames", type=int, default=6, help="frames per configuration, for voltra and VTK alike")
    parser.add_argument("--device", help="the Vulkan device whose name contains this (voltra bench --device)")
    parser.add_argument("--passes", type=int, default=1, help="VTK's passes over its steps; the smallest median is kept")
    parser.add_argument("--no-peers", action="store_true", help="skip VTK")
    parser.add_argument("--name", help="file name in docs/performance/ (default: from the device and the CPU)")
    args = parser.parse_args()
    if not os.access(args.voltra, os.X_OK):
        sys.exit(f"performance_report: no voltra binary at {args.voltra}; build first (scripts/build.sh) or pass --voltra")
    if not args.no_peers:
        accuracy_report.ensure_packages()
    os.makedirs(args.work, exist_ok=True)
    volume = os.path.join(args.work, "vol256.raw")
    if not os.path.exists(volume):
        subprocess.run(["/usr/bin/python3", os.path.join(SHARED, "make_volume.py"), args.work], check=True,
                       stdout=subprocess.DEVNULL)

    run = {"source": "scripts/performance_report.py",
           "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "machine": describe_machine(),
           "voltra": dict(commit(), build_type=build_type(args.voltra), validation=False),
           "quick": args.quick,
           "load_average_1min": {"before": load_average()}}
    bench_json = os.path.join(args.work, "bench.json")
    command = [args.voltra, "bench", "--volume", volume, "-o", bench_json, "--frames", str(args.frames)]
    if args.quick:
        command.append("--quick")
    if args.device:
        command += ["--device", args.device]
    log("$ " + " ".join(command))
    subprocess.run(command, check=True)
    shutil.copyfile(bench_json, os.path.join(ROOT, "bench.json"))
    with open(bench_json) as f:
        run["bench"] = json.load(f)
    run["bench_command"] = ["voltra"] + command[1:]
    run["load_average_1min"]["after_bench"] = load_average()

    if not args.no_peers:
        steps = sorted({r["step"] for r in run["bench"]["results"] if r["mode"] == "composite"}, reverse=True)
        run["peers"] = run_peers(args.work, volume, steps, args.frames, args.passes)
        run["load_average_1min"]["after_peers"] = load_average()

    os.makedirs(DATA, exist_ok=True)
    name = args.name or slug(run["bench"]["device"].split(" (")[0] + " " + run["machine"]["cpu"])
    path = os.path.join(DATA, name + ".json")
    with open(path + ".partial", "w") as f:
        json.dump(run, f, indent=1)
    os.replace(path + ".partial", path)
    log(f"wrote {path} and {os.path.join(ROOT, 'bench.json')}")
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "performance_doc.py")], check=True)


if __name__ == "__main__":
    main()
