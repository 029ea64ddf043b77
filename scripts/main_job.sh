#!/usr/bin/env bash
# The main job (called by scripts/main.sh after installing and building). Writes into
# reports/main/ (not committed):
#  1. render/: a short hardware-version-3 stereo sequence of the built-in trajectory (20 frames
#     at 100 FPS from t = 0.26 s: a fixation, the first saccade and the next fixation; both
#     eyes) -- 8-bit images, 12-bit raw images, truth.jsonl and contact sheets;
#  2. detection/: a small deterministic detection benchmark set (every condition of
#     scenes/benchmarks/detection.yaml, 2 sequences x 10 frames x 2 eyes), tracked by the final
#     and the baseline detectors and compared with the truth: detection/report/report.md.
#  3. gaze2d/: the 2D gaze study (issue 4, thesis 4.2/4.4) with the defaults of
#     scenes/study/gaze2d.yaml: simulated participants' eye images rendered, tracked, calibrated
#     with 5, 9 and 16 points and tested on the 9-point test, for the thesis polynomial and the
#     stronger mappings: gaze2d/index.html, summary.json, CSVs, plots. The full study is
#     `build/bin/purkinje study gaze2d --full --seed 1 --out DIR`.
# Prints a one-line summary per step, the detection table and the 2D study's table.
# The full detection set (8 sequences x 20 frames per condition, 3520 images) is
#   build/bin/purkinje dataset detection --out out/detection && \
#   build/bin/purkinje eval detection --dataset out/detection
set -euo pipefail
cd "$(dirname "$0")/.."
out=reports/main
rm -rf "$out"
mkdir -p "$out"
build/bin/purkinje render --scene scenes/hardware/v3.yaml --subject scenes/subjects/default.yaml \
  --frames 20 --start-s 0.26 --eye both --seed 1 --out "$out/render" | tee "$out/render_summary.txt"
echo "[main_job] $(wc -l < "$out/render/truth.jsonl") truth records, images and contact sheets in $out/render/"
build/bin/purkinje dataset detection --spec scenes/benchmarks/detection.yaml --sequences 2 \
  --frames-per-sequence 10 --out "$out/detection"
build/bin/purkinje eval detection --dataset "$out/detection" --detector both | tee "$out/detection_summary.txt"
build/bin/purkinje study gaze2d --seed 1 --out "$out/gaze2d" | tee "$out/gaze2d_summary.txt"
