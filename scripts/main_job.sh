#!/usr/bin/env bash
# The main job (called by scripts/main.sh after installing and building): renders a short
# hardware-version-3 stereo sequence of the built-in trajectory (20 frames at 100 FPS from
# t = 0.26 s: a fixation, the first saccade and the next fixation; both eyes) into
# reports/main/ -- 8-bit images, 12-bit raw images, truth.jsonl and contact sheets -- and
# prints a one-line summary; then runs the 2D gaze study (below).
set -euo pipefail
cd "$(dirname "$0")/.."
out=reports/main
rm -rf "$out"
mkdir -p "$out"
build/bin/purkinje render --scene scenes/hardware/v3.yaml --subject scenes/subjects/default.yaml \
  --frames 20 --start-s 0.26 --eye both --seed 1 --out "$out" | tee "$out/summary.txt"
lines=$(wc -l < "$out/truth.jsonl")
echo "[main_job] $lines truth records, images and contact_sheet.png in $out/"

# The 2D gaze accuracy study (issue 4, thesis 4.2/4.4): the default of scenes/study/gaze2d.yaml
# (a few participants at a reduced frame rate; `--full` gives the whole study). Writes
# reports/main/gaze2d/index.html, summary.json and CSVs, and prints the table 4.1/4.2 layout.
build/bin/purkinje study gaze2d --seed 1 --out "$out/gaze2d" | tee "$out/gaze2d_summary.txt"
