#!/usr/bin/env bash
# Formats voltra's C++ sources with .clang-format (clang-format 14), or with --check reports
# every file that is not formatted and exits 1 (the test suite runs the check).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=(-i)
if [ "${1:-}" = "--check" ]; then mode=(--dry-run -Werror); fi
find engine apps tests fuzz -name '*.cpp' -o -name '*.hpp' | sort | xargs clang-format --style=file "${mode[@]}"
