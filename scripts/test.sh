#!/usr/bin/env bash
# One command for the whole test suite: install dependencies, build, run every test.
# GPU tests run on lavapipe with Vulkan validation layers on.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
