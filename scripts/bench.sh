#!/usr/bin/env bash
# The benchmark of README.md: writes the workload volume with ../shared/bench/make_volume.py
# and runs `voltra bench` on it. Arguments go to `voltra bench` (e.g. --quick).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh --target voltra
work="${TMPDIR:-/tmp}/voltra-bench"
mkdir -p "$work"
[ -f "$work/vol256.raw" ] || /usr/bin/python3 ../shared/bench/make_volume.py "$work" > /dev/null
./build/apps/voltra/voltra bench --volume "$work/vol256.raw" -o bench.json "$@"
