#!/usr/bin/env bash
# Builds cartpole for release and installs it, so that `cartpole ...` works from any directory:
#   <prefix>/bin/cartpole, <prefix>/lib/libcartpole_*.a, <prefix>/include/cartpole/,
#   <prefix>/lib/cmake/cartpole/ (find_package(cartpole)), <prefix>/share/cartpole/{models,scenarios}/
# Usage: scripts/install.sh [PREFIX]    (default /usr/local, whose bin/ is on PATH)
# Environment: BUILD_DIR (default build/install), CMAKE_ARGS (extra configure arguments, e.g.
#              "-DCARTPOLE_WITH_RENDER=OFF -DCARTPOLE_WITH_PLOTS=OFF"). Needs scripts/setup.sh's
# packages. Installs as root, with sudo otherwise (only the install step needs it).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix="${1:-/usr/local}"
build="${BUILD_DIR:-build/install}"

# Only what gets installed: the libraries and the command, no tests or benchmarks.
# shellcheck disable=SC2086
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCARTPOLE_BUILD_TESTS=OFF -DCARTPOLE_BUILD_BENCH=OFF ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$(nproc)"

sudo=()
if [ "$(id -u)" -ne 0 ] && ! { mkdir -p "$prefix" 2>/dev/null && [ -w "$prefix" ]; }; then
  command -v sudo >/dev/null || { echo "install: $prefix is not writable and sudo was not found; run as root" >&2; exit 1; }
  sudo=(sudo)
fi
"${sudo[@]}" cmake --install "$build" >/dev/null
echo "install: cartpole installed under $prefix ($prefix/bin/cartpole)"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "install: $prefix/bin is not on PATH; add it: export PATH=\"$prefix/bin:\$PATH\"" >&2 ;;
esac
