# 2D gaze accuracy protocol (thesis 3.5 and 4.2): calibration layouts, the 9-point accuracy test
# and their timing. Positions are in percent of the screen (x from the left, y from the top),
# as figure 4.5 gives them; they are converted to screen pixels for the screen below.

screen:                      # one eye's screen in the da Vinci stereo viewer (thesis 4.1, 4.4)
  # Barco MCD214 CRT, 11.2 x 8.4 in. The thesis does not state the resolution; we assume the
  # console's standard-definition video, 640 x 480 (4:3, square pixels of 0.4445 mm).
  width_px: 640
  height_px: 480
  width_mm: 284.48
  height_mm: 213.36
  viewing_distance_mm: 457.2 # 18 in (thesis 4.4, eq 4.1)

calibration:                 # thesis 3.5: 5, 9 or 16 targets, 2.5 s each, the target shrinking
  seconds_per_target: 2.5
  target_radius_start_px: 16 # the target shrinks linearly from this radius ...
  target_radius_end_px: 2    # ... to a small point ...
  shrink_duration_s: 1.5     # ... over this time after onset, then stays at the end radius
  layouts:
    # Figures 4.3 and 4.4 are missing from the text. We place the 5- and 9-point targets on the
    # extent of the 16-point grid (x 20..80 %, y 23..75 %): 9 points on a 3x3 grid, 5 points at
    # its corners and centre.
    "5": [[50, 49], [20, 23], [80, 23], [20, 75], [80, 75]]
    "9": [[20, 23], [50, 23], [80, 23],
          [20, 49], [50, 49], [80, 49],
          [20, 75], [50, 75], [80, 75]]
    # Figure 4.5 (given in the text): a 4x4 grid; the rows are at 23, 41, 59, 75 % (the last
    # spacing is 16 % where the others are 18 %; kept as printed).
    "16": [[20, 23], [40, 23], [60, 23], [80, 23],
           [20, 41], [40, 41], [60, 41], [80, 41],
           [20, 59], [40, 59], [60, 59], [80, 59],
           [20, 75], [40, 75], [60, 75], [80, 75]]

test:                        # thesis 4.2: nine test positions (figure 4.6), 3 s each
  seconds_per_target: 3.0
  # Figure 4.6 is missing from the text. We use a 3x3 grid between the calibration rows and
  # columns (x 35/50/65 %, y 36/49/62 %) plus nothing outside the calibrated area, so that the
  # test measures interpolation, as the thesis' 9-point test appears to.
  layout: [[35, 36], [50, 36], [65, 36],
           [35, 49], [50, 49], [65, 49],
           [35, 62], [50, 62], [65, 62]]
