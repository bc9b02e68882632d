#!/usr/bin/env bash
# The viewer's benchmark (docs/viewer.md): `voltra view` on the 256^3 workload volume of
# ../shared/bench (shaded, step 0.5) in a 768x768 window under Xvfb, replaying an orbit of
# 2 degrees per frame (once every resolution level is built), a pause, and a second orbit; prints the frame times and leaves the
# frames log in $TMPDIR/voltra-bench/view-frames.json. A benchmark, not a test: the figures
# depend on the machine and its load. Arguments go to `voltra view` (e.g. --budget-ms 60).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh --target voltra
work="${TMPDIR:-/tmp}/voltra-bench"
mkdir -p "$work"
[ -f "$work/vol256.raw" ] || /usr/bin/python3 ../shared/bench/make_volume.py "$work" > /dev/null
/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
scene = json.load(open("../shared/bench/workload-256-shaded.json"))
scene["volume"]["file"] = work + "/vol256.raw"
scene["image"]["width"] = scene["image"]["height"] = 768
json.dump(scene, open(work + "/view-scene.json", "w"), indent=1)
events = {"events": [
    {"still": True},
    {"orbit": [2, 0], "frames": 60},
    {"still": True},
    {"idle": 10},
    {"orbit": [0, 2], "frames": 30},
    {"still": True},
]}
json.dump(events, open(work + "/view-events.json", "w"), indent=1)
PY
xvfb-run -a -s "-screen 0 1024x1024x24" ./build/apps/voltra/voltra view "$work/view-scene.json" \
  --script "$work/view-events.json" --frames-log "$work/view-frames.json" "$@"
/usr/bin/python3 - "$work/view-frames.json" <<'PY'
import json, statistics, sys
log = json.load(open(sys.argv[1]))
frames = log["frames"]
print("device:", log["device"])
for stage in ("interactive", "full", "refining"):
    rows = [f for f in frames if f["stage"] == stage]
    if not rows:
        continue
    sizes = sorted({(f["width"], f["height"]) for f in rows})
    print(f"{stage}: {len(rows)} frames at {sizes}; render ms median {statistics.median(f['render_ms'] for f in rows):.1f}, "
          f"frame ms median {statistics.median(f['frame_ms'] for f in rows):.1f} "
          f"({1000 / statistics.median(f['frame_ms'] for f in rows):.1f}/s)")
print("full quality after the last input (ms):", [round(ms) for ms in log["full_quality_after_input_ms"]])
PY
