#!/usr/bin/env bash
# Configures and builds Purkinje (Release) into build/; executables land in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PURKINJE_JOBS:-$(nproc)}
launcher=()
# ccache is optional: it only speeds up rebuilds (and builds in several worktrees) where it is installed.
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [[ ! -f build/build.ninja ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
fi
cmake --build build -j "$jobs"
