#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors (the "ci" preset), and runs every test:
# unit, integration and the regression goldens. Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" "$@"
