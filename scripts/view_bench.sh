#!/usr/bin/env bash
# The viewer's benchmark (docs/viewer-performance.md): `voltra view` on the 256^3 workload
# volume of ../shared/bench in a 768x768 window under Xvfb, replaying orbits and pauses
# (scripts/viewer_report.py says which); prints the frame times. A benchmark, not a test.
# With --report first: the run is also kept in docs/viewer/ and docs/viewer-performance.md
# rewritten. Other arguments go to `voltra view` (e.g. --budget-ms 60).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh --target voltra
keep=()
if [ "${1:-}" = "--report" ]; then
  shift
  keep=(--keep)
fi
exec /usr/bin/python3 scripts/viewer_report.py "${keep[@]}" -- "$@"
