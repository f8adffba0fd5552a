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
  # cartpole identify: the nonlinear least-squares fit (src/identify/)
  libceres-dev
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
  # tests/report/ (label report) loads the report pages in a headless Chromium: /usr/bin/chromium
  # --headless=new --no-sandbox, its DOM and a screenshot; without it that test fails
  chromium
  # fuzzing (scripts/fuzz.sh) and the asan and tsan presets of scripts/test.sh: clang and its
  # runtimes (libFuzzer, ASan, UBSan, TSan), which clang only recommends and
  # --no-install-recommends would leave out
  clang libclang-rt-14-dev
  # scripts/bench_report.sh composes its report with the standard library's json
  python3-minimal
  # the Python module cartpole (python/, docs/python.md): pybind11 and the interpreter's headers
  # to build it, numpy for its tape arrays, pytest for tests/python/, scipy for the LQR example
  # examples/python/lqr_with_scipy.py (which tests/python/test_examples.py runs)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-scipy
  # the one-node Slurm cluster of tests/slurm (scripts/slurm_test_cluster.sh): slurm-wlm brings
  # slurmctld, slurmd and the client tools (sbatch, squeue, scontrol, sinfo, scancel), munge the
  # munged/mungekey/munge/unmunge that its auth/munge plugin talks to. The harness runs its own
  # daemons in a temporary directory; the system services these packages ship are not started
  # at install (see policy-rc.d below) and are not used.
  slurm-wlm munge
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
# Package scripts start their services through invoke-rc.d / deb-systemd-invoke (munge's; and
# slurmd's and slurmctld's, which have no /etc/slurm/slurm.conf to run with). Where no
# policy-rc.d forbids that already (Docker images ship one; a plain Debian host does not), one
# that answers "denied" (101) is in place during the install, so no daemon is left running.
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
  "${sudo[@]}" sh -c "printf '#!/bin/sh\\nexit 101\\n' > $policy && chmod 0755 $policy"
  trap '"${sudo[@]}" rm -f "$policy"' EXIT
fi
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
