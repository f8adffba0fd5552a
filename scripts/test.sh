#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors (the "ci" preset), and runs every test:
# unit, integration and the regression goldens. Then the same suite under AddressSanitizer +
# UndefinedBehaviorSanitizer (the "asan" preset, clang, build/asan; all but the `package` label),
# the tests of the code that runs on more than one thread under ThreadSanitizer (the "tsan"
# preset, clang, build/tsan; `ctest -L threads`), and a fuzz smoke of the input readers
# (scripts/fuzz.sh, on the fuzz targets the asan build made).
# Usage: scripts/test.sh [extra ctest arguments, given to each ctest run]
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step's time at its end (the 45-minute budget on 2 cores is tracked from these lines).
step_started=$SECONDS
step_done() { echo "test: $1 took $((SECONDS - step_started)) s (total $SECONDS s)"; step_started=$SECONDS; }
scripts/setup.sh
step_done setup
echo "test: ci: release build, warnings as errors, the whole suite"
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
step_done "ci build"
ctest --preset ci -j "$(nproc)" "$@"
step_done "ci suite"
echo "test: asan: ASan + UBSan build, the whole suite but the package tests"
cmake --preset asan
cmake --build --preset asan -j "$(nproc)"
step_done "asan build"
ctest --preset asan -j "$(nproc)" "$@"
step_done "asan suite"
echo "test: tsan: ThreadSanitizer build of the threaded tests, ctest -L threads"
cmake --preset tsan
cmake --build --preset tsan -j "$(nproc)"
step_done "tsan build"
ctest --preset tsan -j "$(nproc)" "$@"
step_done "tsan suite"
# A short libFuzzer smoke of every input reader (its targets were built with the asan preset).
echo "test: fuzz: libFuzzer smoke of the input readers"
scripts/fuzz.sh
step_done "fuzz smoke"
