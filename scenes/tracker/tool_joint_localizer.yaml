# Marker-free localisation of the instrument's distal joint (core/calib/tool_joint_localizer.h),
# thesis 3.6.3: the hand-eye calibration's tool point is "the last joint on the distal end",
# which the thesis clicked by hand. Geometry from the instrument's drawing (ours: the large needle
# driver of assets/endoscope, landmarks jaw_joint (0,0,0) and shaft_end (0,0,-9) mm; shaft
# 8.4 mm diameter, metal wrist 6.4 mm). The jaws, clevis and roll do not enter the model.
tool_joint_localizer:
  tool_chroma_max_dn: 20.0     # instrument pixels: R - (G + B) / 2 below this (tissue >= ~30 DN)
  open_radius_px: 1            # opening of the mask (noise specks)
  min_area_px: 3000            # the instrument seen at 60-150 mm is >= ~20000 px
  max_area_fraction: 0.6
  min_elongation: 1.8          # sqrt of the component's principal moments ratio
  border_margin_px: 3          # the shaft enters from the image border
  shaft_radius_mm: 4.2
  wrist_radius_mm: 3.2
  shaft_end_to_joint_mm: 9.0
  station_step_px: 1.0
  width_drop_fraction: 0.12    # 8.4 -> 6.4 mm is a 24 % drop
  shaft_end_margin_px: 12.0    # stations this close to the shaft end are not fitted
  edge_search_px: 4.0
  min_edge_points: 12          # per silhouette side
  huber_px: 0.5
  max_edge_rms_px: 0.5         # robust sd (1.4826 MAD) of the edge residuals
  depth_range_mm: [20.0, 300.0]
  step_search_mm: 4.0          # shaft-to-wrist step searched +- this around the width drop
  level_near_mm: 0.8           # step levels: medians over [near, far] mm before / after
  level_far_mm: 2.5
  band_fraction: 0.5           # grey band across the axis: +- this x the wrist radius
  min_step_contrast_dn: 15.0   # black shaft ~15 DN, metal wrist ~60-150 DN
  image_margin_px: 4
