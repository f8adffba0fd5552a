#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors (the "ci" preset), and runs every test:
# unit, integration and the regression goldens; then a fuzz smoke of the input readers
# (scripts/fuzz.sh). Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" "$@"
# A short libFuzzer smoke of every input reader (clang, ASan, UBSan; its own build in build/fuzz).
scripts/fuzz.sh
