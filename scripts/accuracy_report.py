#!/usr/bin/python3
"""Measures voltra's error against time on the accuracy anchor scene and writes docs/accuracy.md.

usage: scripts/accuracy_report.py [--voltra build/apps/voltra/voltra] [--work DIR] [--frames 5] [--passes 3]
                                  [--no-peers] [--quick] [--only-estimate]

Steps, all on this machine in one run:
  1. ../shared/bench/make_volume.py writes vol128.raw into the work folder;
  2. the anchor scene (../shared/bench/workload-128-oblique.json) is written with that
     volume, with two copies: unshaded (no `shading`) and without its specular term (ks 0);
  3. scripts/peers_vtk.py renders them with VTK's GPU and FixedPoint raycasters (under
     xvfb-run, on llvmpipe) at several sample distances;
  4. `voltra study` runs the default one-factor-at-a-time design on the shaded scene and
     step sweeps on the two copies, each with the VTK images as peers (measured against
     the study's own reference) and, for the shaded scene, the figures quoted in workload.md;
  5. `voltra study --error-estimate --target-rmse` runs on the shaded and unshaded scenes:
     each configuration's own error estimate beside its measured error, early termination at
     0.99, 0.999, 0.9999 and off, and what `voltra render --target-rmse` picks for a few targets;
  6. `voltra render --error-estimate` renders the anchor and seven datasets at each threshold
     into an 8-bit PNG: the samples each threshold costs, the light it drops (the estimate's
     early-termination term), the step's term and the PNG's rounding (termination.json);
  7. the studies' JSON, CSV and plots are copied to docs/accuracy/, and
     scripts/accuracy_doc.py writes docs/accuracy.md from them.

Needs, beyond the build (scripts/setup.sh): python3-vtk9, xvfb and xauth (the VTK peers);
they are installed with apt-get when missing. Nothing in the test suite needs them.
Runs in about 10-20 minutes on 2 cores.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "bench")
DATA = os.path.join(os.path.dirname(ROOT), "shared", "data")
DOCS = os.path.join(ROOT, "docs")
FIGURES = os.path.join(DOCS, "accuracy")

# Debian packages for the peers only (the build's are in scripts/setup.sh), with why.
PEER_PACKAGES = [
    ("python3-vtk9", "VTK 9.1's volume mappers, the measured peers"),
    ("xvfb", "a virtual X server: Debian's VTK has no EGL or OSMesa window, only X11"),
    ("xauth", "xvfb-run needs it"),
    ("python3-numpy", "make_volume.py and the peers' volume"),
]

SHADED_STEPS = "8,4,2,1.5,1,0.75,0.5,0.35,0.25,0.125,0.0625"
UNSHADED_STEPS = "8,4,2,1,0.5,0.25,0.125,0.0625"
LAYERS_TABLE_STEPS = "1,0.5,0.25,0.125,0.0625"
VTK_STEPS = "4,2,1,0.5,0.25,0.125"
CONVENTION_STEPS = "2,0.5"
TARGETS = [(50.0, 1.0e-3), (8.0, 5.0e-3)]  # the issue's, on the shaded anchor scene
ESTIMATE_STEPS = "4,2,1,0.5,0.25,0.125"
ESTIMATE_TERMINATIONS = "0.99,0.999,0.9999,false"
TARGET_RMSES = "3e-3,1e-3,3e-4,1e-4"
THRESHOLDS = ["0.99", "0.999", "0.9999", "false"]
# The scenes of the termination measurement: the anchor (below) and datasets with default
# settings, CTs with the bone preset, all at 256 x 256.
TERMINATION_DATASETS = [
    ("brainmask.mgz", []), ("FLAIR.nrrd", []), ("MNI152_2009_template.nii.gz", []),
    ("shear.nii.gz", ["--set", "transfer_function.preset=ct-bone"]), ("walnut/walnut.vvd", []),
    ("frog/frogtissue.mhd", []), ("LIDC2.vti", ["--set", "transfer_function.preset=ct-bone"]),
]
# A finer reference than the study's default 1/32: the finest step studied is 1/16, and the
# midpoint rule's error goes as the step squared, so 1/64 leaves the reference 16 times
# more accurate than the most accurate configuration of the same method.
REFERENCE = ["--reference-step", "0.015625"]


def log(message):
    print(f"accuracy_report: {message}", file=sys.stderr, flush=True)


def run(command, **kwargs):
    log("$ " + " ".join(command))
    subprocess.run(command, check=True, **kwargs)


def ensure_packages():
    missing = [p for p, _ in PEER_PACKAGES
               if subprocess.run(["dpkg-query", "-W", "-f=${Status}", p], capture_output=True, text=True)
               .stdout.find("install ok installed") < 0]
    if not missing:
        return
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    run(sudo + ["apt-get", "update", "-qq"], env=env)
    run(sudo + ["apt-get", "install", "-y", "-qq", "--no-install-recommends"] + missing, env=env)


def load_average():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def write_scenes(work):
    run(["/usr/bin/python3", os.path.join(SHARED, "make_volume.py"), work], stdout=subprocess.DEVNULL)
    with open(os.path.join(SHARED, "workload-128-oblique.json")) as f:
        scene = json.load(f)
    scene["volume"]["file"] = os.path.join(work, "vol128.raw")
    shaded = os.path.join(work, "anchor.json")
    with open(shaded, "w") as f:
        json.dump(scene, f, indent=1)
    scene["shading"]["ks"] = 0.0
    nospec = os.path.join(work, "anchor-no-specular.json")
    with open(nospec, "w") as f:
        json.dump(scene, f, indent=1)
    del scene["shading"]
    unshaded = os.path.join(work, "anchor-unshaded.json")
    with open(unshaded, "w") as f:
        json.dump(scene, f, indent=1)
    # Sharp iso-layers: opacity peaks 0.02 wide in windowed value, where a step of a voxel
    # jumps over a layer on some rays and lands on it on others: pre-integration's case.
    scene["transfer_function"] = {"points": [
        [0.0, 0.2, 0.4, 1.0, 0.0], [0.33, 0.2, 0.4, 1.0, 0.0], [0.34, 0.3, 0.6, 1.0, 0.6], [0.35, 0.2, 0.4, 1.0, 0.0],
        [0.59, 1.0, 0.7, 0.3, 0.0], [0.6, 1.0, 0.7, 0.3, 0.9], [0.61, 1.0, 0.7, 0.3, 0.0], [1.0, 1.0, 0.7, 0.3, 0.0]]}
    layers = os.path.join(work, "anchor-layers.json")
    with open(layers, "w") as f:
        json.dump(scene, f, indent=1)
    return shaded, unshaded, nospec, layers


def render_vtk(scene, out, frames, passes, mappers, steps, convention):
    command = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", "/usr/bin/python3", os.path.join(ROOT, "scripts", "peers_vtk.py"),
               scene, "-o", out, "--mapper", mappers, "--steps", steps, "--frames", str(frames), "--passes", str(passes),
               "--convention", convention]
    # On a loaded machine Xvfb is sometimes not accepting connections yet when VTK opens
    # its window ("bad X server connection"): one retry, after a pause.
    try:
        run(command)
    except subprocess.CalledProcessError:
        log("VTK's run failed; retrying once")
        time.sleep(5)
        run(command)
    with open(os.path.join(out, "peers.json")) as f:
        measured = json.load(f)
    for p in measured["points"]:
        p["image"] = os.path.join(out, p["image"])
    return measured["points"]


def vtk_peers(scene, out, frames, passes, quoted, convention_check=False, mappers="gpu,fixed"):
    """VTK's measured points (images for voltra to measure), plus the quoted figures."""
    points = []
    if out:
        points += render_vtk(scene, out, frames, passes, mappers, VTK_STEPS, "voltra")
        if convention_check:  # VTK's own box, half a voxel short of voltra's on every side
            points += render_vtk(scene, out + "-vtk-box", frames, passes, "gpu", CONVENTION_STEPS, "vtk")
    if quoted:
        with open(os.path.join(ROOT, "scripts", "peers_quoted.json")) as f:
            points += json.load(f)["points"]
    path = os.path.join(os.path.dirname(scene), os.path.basename(scene).replace(".json", "-peers.json"))
    with open(path, "w") as f:
        json.dump({"points": points}, f, indent=1)
    return path


def study(voltra, scene, out, arguments, peers, frames, passes, targets=()):
    command = [voltra, "study", scene, "-o", out, "--frames", str(frames), "--passes", str(passes)] + arguments
    for ms, rmse in targets:
        command += ["--target", f"{ms:g}:{rmse:g}"]
    if peers:
        command += ["--peers", peers]
    run(command)


def termination(voltra, scenes, work, frames):
    """Each scene at each threshold: samples, time, the estimate's terms and the PNG's rounding."""
    out = {"image": [256, 256], "frames": frames, "thresholds": THRESHOLDS, "scenes": [],
           "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    for name, scene, extra in scenes:
        rows = []
        for threshold in THRESHOLDS:
            report = os.path.join(work, "termination.json")
            run([voltra, "render", scene, "-o", os.path.join(work, "termination.png"), "--report", report,
                 "--frames", str(frames), "--error-estimate", "--set", "image.width=256", "--set", "image.height=256",
                 "--set", f"early_termination={threshold}"] + extra, stdout=subprocess.DEVNULL)
            with open(report) as f:
                r = json.load(f)
            sources = r["error_estimate"]["by_source"]
            rows.append({"early_termination": json.loads(threshold), "samples": r["samples"],
                         "median_gpu_ms": r.get("median_gpu_ms", r["gpu_ms"]), "estimate_rmse": r["error_estimate"]["rmse"],
                         "early_termination_rmse": sources.get("early_termination", {}).get("rmse", 0.0),
                         "step_rmse": sources["step"]["rmse"],
                         "output_rounding_rmse": sources["output_rounding"]["rmse"], "step": r["settings"]["step"]})
        out["scenes"].append({"name": name, "arguments": extra, "rows": rows})
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--voltra", default=os.path.join(ROOT, "build", "apps", "voltra", "voltra"))
    parser.add_argument("--work", help="folder for volumes, references and peers' images (default: a temporary one)")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--passes", type=int, default=3)
    parser.add_argument("--no-peers", action="store_true", help="skip VTK (quoted figures only)")
    parser.add_argument("--quick", action="store_true", help="few steps and one pass: a check of the script, not a report")
    parser.add_argument("--only-estimate", action="store_true",
                        help="steps 5 and 6 only (the error estimate, --target-rmse, early termination by output); the "
                             "other studies are kept from docs/accuracy/")
    args = parser.parse_args()
    if not os.access(args.voltra, os.X_OK):
        sys.exit(f"accuracy_report: no voltra binary at {args.voltra}; build first (scripts/build.sh) or pass --voltra")
    global SHADED_STEPS, UNSHADED_STEPS, VTK_STEPS, CONVENTION_STEPS, LAYERS_TABLE_STEPS, ESTIMATE_STEPS, TARGET_RMSES
    if args.quick:
        SHADED_STEPS, UNSHADED_STEPS, VTK_STEPS, LAYERS_TABLE_STEPS = "4,1,0.25", "4,1,0.25", "2,0.5", "1,0.25"
        ESTIMATE_STEPS, TARGET_RMSES = "2,0.5", "1e-3"
        CONVENTION_STEPS = "2"
        args.passes = 1
    if not args.no_peers and not args.only_estimate:
        ensure_packages()
    work = args.work or tempfile.mkdtemp(prefix="voltra-accuracy-")
    os.makedirs(work, exist_ok=True)
    os.makedirs(FIGURES, exist_ok=True)
    info = {"load_before": load_average()}
    shaded_scene, unshaded_scene, nospec_scene, layers_scene = write_scenes(work)

    if not args.only_estimate:
        peers = {}
        for name, scene in (("shaded", shaded_scene), ("unshaded", unshaded_scene), ("no-specular", nospec_scene)):
            images = None if args.no_peers else os.path.join(work, f"vtk-{name}")
            peers[name] = vtk_peers(scene, images, args.frames, args.passes, quoted=(name == "shaded"),
                                    convention_check=(name == "unshaded"),
                                    mappers="gpu" if name == "no-specular" else "gpu,fixed")

        study(args.voltra, shaded_scene, os.path.join(work, "study-shaded"), ["--steps", SHADED_STEPS] + REFERENCE,
              peers["shaded"], args.frames, args.passes, TARGETS)
        study(args.voltra, unshaded_scene, os.path.join(work, "study-unshaded"),
              ["--sweep", "early_termination=false,0.99", "--sweep", f"step={UNSHADED_STEPS}"] + REFERENCE,
              peers["unshaded"], args.frames, args.passes)
        # The specular term off in both renderers: how much of VTK's shaded error is its Phong highlight.
        study(args.voltra, nospec_scene, os.path.join(work, "study-no-specular"),
              ["--sweep", "early_termination=false", "--sweep", f"step={UNSHADED_STEPS}"] + REFERENCE,
              peers["no-specular"], args.frames, args.passes)
        # Post-classification against pre-integration on sharp layers (no peers).
        study(args.voltra, layers_scene, os.path.join(work, "study-layers"),
              ["--sweep", "classification=post,preintegrated", "--sweep", "early_termination=false",
               "--sweep", f"step={UNSHADED_STEPS}"] + REFERENCE, None, args.frames, args.passes)
        # The same with a finer pre-integration table: where the 256 x 256 table stops it.
        study(args.voltra, layers_scene, os.path.join(work, "study-layers-table"),
              ["--sweep", "classification=preintegrated", "--sweep", "preintegration_size=1024", "--sweep",
               "early_termination=false", "--sweep", f"step={LAYERS_TABLE_STEPS}"] + REFERENCE, None, args.frames, args.passes)
    # The estimate beside the truth, and --target-rmse's picks, with early termination at the
    # thresholds of the policy (docs/scene.md) and off.
    for name, scene in (("estimate-shaded", shaded_scene), ("estimate-unshaded", unshaded_scene)):
        study(args.voltra, scene, os.path.join(work, f"study-{name}"),
              ["--sweep", f"early_termination={ESTIMATE_TERMINATIONS}", "--sweep", f"step={ESTIMATE_STEPS}",
               "--error-estimate", "--target-rmse", TARGET_RMSES] + REFERENCE, None, args.frames, args.passes)
    scenes = [("anchor, shaded", shaded_scene, []), ("anchor, unshaded", unshaded_scene, [])]
    scenes += [(file, os.path.join(DATA, file), extra) for file, extra in TERMINATION_DATASETS]
    with open(os.path.join(FIGURES, "termination.json"), "w") as f:
        json.dump(termination(args.voltra, scenes, work, args.frames), f, indent=1)
    names = ["estimate-shaded", "estimate-unshaded"]
    if not args.only_estimate:
        names = ["shaded", "unshaded", "no-specular", "layers", "layers-table"] + names
    for name in names:
        folder = os.path.join(work, f"study-{name}")
        if name != "layers-table":  # one method: the layers plot and a sentence show it
            shutil.copyfile(os.path.join(folder, "error_vs_time.png"), os.path.join(FIGURES, f"error_vs_time-{name}.png"))
        shutil.copyfile(os.path.join(folder, "study.csv"), os.path.join(FIGURES, f"study-{name}.csv"))
        with open(os.path.join(folder, "study.json")) as f:
            data = json.load(f)
        for p in data.get("peers", []):  # the peers' images stay in the work folder
            p.pop("image", None)
        data["accuracy_report"] = {"load_average_before": info["load_before"], "work_folder": work}
        with open(os.path.join(FIGURES, f"study-{name}.json"), "w") as f:
            json.dump(data, f, indent=1)
    run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "accuracy_doc.py"), "--data", FIGURES,
         "-o", os.path.join(DOCS, "accuracy.md")])
    log(f"wrote {os.path.join(DOCS, 'accuracy.md')} and {FIGURES}/ (work folder: {work})")


if __name__ == "__main__":
    main()
