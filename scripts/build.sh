#!/usr/bin/env bash
# Configures and builds Purkinje (Release) into build/; executables land in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PURKINJE_JOBS:-$(nproc)}
if [[ ! -f build/build.ninja ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$jobs"
