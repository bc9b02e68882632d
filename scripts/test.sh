#!/usr/bin/env bash
# One command for the whole test suite: install dependencies, build, run every test.
# GPU tests run on lavapipe with Vulkan validation layers on; a missing Vulkan device
# fails them here (VOLTRA_REQUIRE_GPU=1) instead of skipping them.
set -euo pipefail
export VOLTRA_REQUIRE_GPU=1
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600

# The I/O and unit tests again under AddressSanitizer and UBSan (VOLTRA_SANITIZE), in
# ./build-asan. Only those two executables are built: they need no GPU (lavapipe under
# ASan is slow, and its leaks at exit are not ours), and -O1 keeps the build short.
cd ..
mkdir -p build-asan
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DVOLTRA_SANITIZE=ON \
  > build-asan/build.log 2>&1 || { cat build-asan/build.log; exit 1; }
cmake --build build-asan -j"$(nproc)" --target voltra_io_tests voltra_unit_tests >> build-asan/build.log 2>&1 \
  || { tail -50 build-asan/build.log; exit 1; }
# Every other test executable is not built here: its placeholder (NOT_BUILT) is skipped.
# Leak checks stay on, less the library leaks listed in scripts/lsan.supp.
LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp" ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 600 -E "NOT_BUILT"
