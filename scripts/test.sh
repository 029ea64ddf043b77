#!/usr/bin/env bash
# The README's second command (and .ci/run): installs what is missing, builds, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
cd build
ctest --output-on-failure -j "${PURKINJE_JOBS:-$(nproc)}" --timeout 900
