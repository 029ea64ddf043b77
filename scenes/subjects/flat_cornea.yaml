# Flatter, aspheric cornea (Navarro-like conic) with a shallow anterior chamber and large
# kappa: stresses the spherical-cornea assumption of the pupil-glint vector (thesis 3.1).
extends: default.yaml
name: flat_cornea
texture_seed: 7
cornea:
  radius_mm: 8.2
  asphericity_q: -0.26
pupil:
  center_to_cornea_center_mm: 4.5
kappa:
  horizontal_deg: 7.0
  vertical_deg: 2.5
