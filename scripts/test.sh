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
scripts/setup.sh
echo "test: ci: release build, warnings as errors, the whole suite"
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" "$@"
echo "test: asan: ASan + UBSan build, the whole suite but the package tests"
cmake --preset asan
cmake --build --preset asan -j "$(nproc)"
ctest --preset asan -j "$(nproc)" "$@"
echo "test: tsan: ThreadSanitizer build of the threaded tests, ctest -L threads"
cmake --preset tsan
cmake --build --preset tsan -j "$(nproc)"
ctest --preset tsan -j "$(nproc)" "$@"
# A short libFuzzer smoke of every input reader (its targets were built with the asan preset).
echo "test: fuzz: libFuzzer smoke of the input readers"
scripts/fuzz.sh
