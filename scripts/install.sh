#!/usr/bin/env bash
# Builds cartpole for release and installs it, so that `cartpole ...` works from any directory:
#   <prefix>/bin/cartpole, <prefix>/lib/libcartpole_*.a, <prefix>/include/cartpole/,
#   <prefix>/lib/cmake/cartpole/ (find_package(cartpole)), <prefix>/share/cartpole/{models,scenarios}/,
#   and, when python3-dev and pybind11-dev are installed, the Python package cartpole in python3's
#   site directory under the prefix (with /usr/local: lib/python3.X/dist-packages, on Debian
#   python3's default sys.path), so `python3 -c "import cartpole"` works from any directory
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
# The Python package, where CMake put it (python/CMakeLists.txt computes the directory).
site=$(sed -n 's/^CARTPOLE_PYTHON_INSTALL_DIR:STRING=//p' "$build/CMakeCache.txt")
if [ -n "$site" ] && [ -f "$prefix/$site/cartpole/__init__.py" ]; then
  python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p;s/^_Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt" | head -n 1)
  echo "install: Python package cartpole in $prefix/$site/cartpole (for ${python:-python3})"
  if ! (cd / && "${python:-python3}" -c "import cartpole" 2>/dev/null); then
    echo "install: $prefix/$site is not on ${python:-python3}'s path; add it: export PYTHONPATH=\"$prefix/$site\"" >&2
  fi
fi
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "install: $prefix/bin is not on PATH; add it: export PATH=\"$prefix/bin:\$PATH\"" >&2 ;;
esac
