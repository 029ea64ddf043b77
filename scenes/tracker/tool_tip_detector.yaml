# Tool-tip bead detector (core/calib/tool_tip_detector.h), used for the hand-eye calibration
# (thesis 3.6.3) and the 3D calibration positions. Score of a pixel = marker channel minus the
# larger of the other two (8-bit DN). Ours: the green bead of assets/endoscope/tip_marker.obj
# scores ~190 DN; grey metal, white highlights and the reddish background score <= ~5 DN.
tool_tip_detector:
  marker_channel: green
  segment_score_dn: 60.0     # blob pixels (about a third of the bead's score)
  weight_floor_dn: 8.0       # noise floor subtracted from the centroid weights (4 sd at 2 DN)
  min_area_px: 5
  max_area_px: 4000
  min_axis_ratio: 0.80       # a bead partly hidden by the jaws is rejected (not round)
  border_margin_px: 2
  centroid_grow_px: 2        # anti-aliased rim pixels below the threshold count in the centroid
