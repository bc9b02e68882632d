#!/usr/bin/env bash
# One command for a newcomer: install dependencies, build, and render the built-in demo
# scene (no dataset needed) to demo.png, with its report in demo.json.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh --target voltra
./build/apps/voltra/voltra render -o demo.png --report demo.json
echo "wrote $(pwd)/demo.png and demo.json"
