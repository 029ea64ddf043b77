#!/usr/bin/env bash
# Installs the Debian packages Purkinje needs, only those that are missing.
# Usage: scripts/install_deps.sh            (core set: build, tests, simulator, reports)
#        PURKINJE_WITH_ROS=1 scripts/install_deps.sh   (adds ROS 1 for the dVRK bridge)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopencv-dev opencv-data libeigen3-dev libceres-dev
  libosmesa6-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  gnuplot-nox
)
if [[ "${PURKINJE_WITH_ROS:-0}" == 1 ]]; then
  packages+=(ros-core-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then
  echo "[install_deps] all ${#packages[@]} packages present"
  exit 0
fi
echo "[install_deps] installing: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
