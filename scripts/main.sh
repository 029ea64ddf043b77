#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the main job.
# Main job (scripts/main_job.sh): a short rendered v3 sequence with truth and contact sheets, a
# small detection benchmark with its report, and the default 2D gaze study, under reports/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
scripts/main_job.sh "$@"
