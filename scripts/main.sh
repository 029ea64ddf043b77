#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the main job.
# Main job (for now): render a short hardware-version-3 sequence, then write its contact
# sheet and ground truth under reports/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
scripts/main_job.sh "$@"
