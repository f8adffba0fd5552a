#!/usr/bin/env bash
# Installs every Debian 12 package cartpole needs to build, test and run. Idempotent: packages
# already present are skipped, and nothing is installed when all are there. Works as root; uses
# sudo otherwise.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # physics and models
  libbullet-dev liburdfdom-dev liburdfdom-headers-dev libconsole-bridge-dev libtinyxml2-dev
  libeigen3-dev
  # configuration, CLI, output formats
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpng-dev
  # SHA-256 of the model files a run directory carries (OpenSSL's libcrypto)
  libssl-dev
  # campaign results database
  libsqlite3-dev
  # rendering and video
  libosmesa6-dev libfreetype-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  # mesh visuals (STL, OBJ, COLLADA) in videos; physics never reads meshes
  libassimp-dev
  # plots
  libplplot-dev plplot-driver-cairo
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # fuzzing (scripts/fuzz.sh): clang and its runtimes (libFuzzer, ASan, UBSan), which clang only
  # recommends and --no-install-recommends would leave out
  clang libclang-rt-14-dev
  # scripts/bench_report.sh composes its report with the standard library's json
  python3-minimal
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages already installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
else
  command -v sudo >/dev/null || { echo "setup: not root and sudo not found; install as root: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
