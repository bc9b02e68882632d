#!/usr/bin/env bash
# The benchmark (docs/performance.md): writes the workload volume with
# ../shared/bench/make_volume.py and runs `voltra bench` on it, leaving bench.json.
# Arguments go to `voltra bench` (e.g. --quick).
# With --report first: scripts/performance_report.py instead, which also renders the VTK
# peer, keeps the run in docs/performance/ and rewrites docs/performance.md; the other
# arguments go to it (--quick, --frames N, --device NAME, --no-peers, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh --target voltra
if [ "${1:-}" = "--report" ]; then
  shift
  exec /usr/bin/python3 scripts/performance_report.py "$@"
fi
work="${TMPDIR:-/tmp}/voltra-bench"
mkdir -p "$work"
[ -f "$work/vol256.raw" ] || /usr/bin/python3 ../shared/bench/make_volume.py "$work" > /dev/null
./build/apps/voltra/voltra bench --volume "$work/vol256.raw" -o bench.json "$@"
