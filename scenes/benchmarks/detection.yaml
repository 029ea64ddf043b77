# Default synthetic benchmark set for eye-feature detection (issue 3): generated
# deterministically from this file by `purkinje dataset detection`, evaluated by
# `purkinje eval detection`. Paths are relative to the repository root.
#
# Each condition renders `sequences` short sequences of `frames_per_sequence` frames at the
# hardware's frame rate, both eyes, so the tracker runs in tracking mode within a sequence and
# in search mode at every sequence start. Gaze follows a smooth random path (sum of three
# sinusoids per axis, random phases) inside +-gaze_range_deg; pupil diameter and head slip vary
# per sequence. 11 conditions x 8 x 20 frames x 2 eyes = 3520 images.

seed: 20261213
sequences: 8
frames_per_sequence: 20

defaults:
  hardware: scenes/hardware/v3.yaml
  subject: scenes/subjects/default.yaml
  gaze_range_deg: [18, 12]          # yaw, pitch amplitude
  gaze_speed_deg_s: 25              # typical speed of the smooth path (pursuit-like)
  pupil_diameter_mm: [3.0, 6.0]     # uniform per sequence
  head_offset_mm: 1.0               # uniform per sequence in each axis, +-
  blink: [0.0, 0.0]                 # lid closure range, uniform per frame
  exposure_scale: 1.0               # multiplies the hardware exposure (low light < 1)
  gain_scale: 1.0
  noise: true
  samples_per_pixel: 4

conditions:
  - name: clean                     # v3, default subject, moderate gaze, sensor noise on
  - name: hw_v1
    hardware: scenes/hardware/v1.yaml
  - name: hw_v2
    hardware: scenes/hardware/v2.yaml
  - name: hw_v3
    subject: scenes/subjects/dark_iris.yaml
  - name: glasses
    subject: scenes/subjects/glasses.yaml
  - name: eyelid_occlusion
    subject: scenes/subjects/narrow_lids.yaml
    blink: [0.25, 0.55]
  - name: eyelashes
    subject: scenes/subjects/mascara.yaml
  - name: low_light
    exposure_scale: 0.25
    gain_scale: 4.0
  - name: extreme_gaze
    gaze_range_deg: [32, 24]
  - name: motion_blur
    gaze_speed_deg_s: 350           # saccade-like speeds during the exposure
  - name: blink
    blink: [0.85, 1.0]
