# Default participant population for the simulated studies (issue 4 2D study, issue 5 depth
# perception). Read by sim/participant/participant.h (PopulationModel).
#
# Each parameter is either a number (same for everyone), {mean, sd, min, max} (normal,
# truncated to [min, max]) or {min, max} (uniform). `eye_sd` adds an independent per-eye
# deviation around the participant's value (the two eyes of one person are alike).
# Sources: the specification's reference.md ("ref": literature numbers), thesis sections as cited.
name: default

anatomy:
  cornea_radius_mm: {mean: 7.8, sd: 0.25, min: 7.0, max: 8.7, eye_sd: 0.04}   # ref: 7.7-7.8
  cornea_asphericity_q: {mean: -0.26, sd: 0.15, min: -0.7, max: 0.2}          # ref: Navarro -0.26
  # Single effective index at the 850-890 nm LED wavelength: the keratometric 1.3375 is a
  # visible-light value and the aqueous drops by about 0.006 at 850 nm (ref), as in
  # scenes/subjects/default.yaml.
  cornea_refractive_index: 1.3315
  cornea_center_to_rotation_mm: {mean: 5.0, sd: 0.4, min: 4.3, max: 5.6}      # ref D: 4.3-5.6
  pupil_center_to_cornea_center_mm: {mean: 4.3, sd: 0.12, min: 4.0, max: 4.6} # ref K: 4.2-4.5
  eyeball_radius_mm: {mean: 12.0, sd: 0.35, min: 11.0, max: 13.0}             # ref: about 12
  iris_radius_mm: {mean: 5.9, sd: 0.25, min: 5.1, max: 6.5}                   # ref: 11.8 diameter
  kappa_horizontal_deg: {mean: 5.0, sd: 1.2, min: 2.0, max: 8.0, eye_sd: 0.4} # nasal +; thesis 4-5
  kappa_vertical_deg: {mean: 1.5, sd: 0.8, min: -1.0, max: 3.5, eye_sd: 0.3}  # up +; thesis 1.5
  pupil_shift_mm_per_mm: {mean: 0.03, sd: 0.01, min: 0.0, max: 0.06}         # ref: +-0.03
  iris_albedo: {min: 0.25, max: 0.60, eye_sd: 0.01}  # near-IR: dark brown (low) to light blue
  sclera_albedo: {mean: 0.75, sd: 0.04, min: 0.6, max: 0.9}
  skin_albedo: {mean: 0.60, sd: 0.08, min: 0.4, max: 0.8}
  lid_aperture_mm: {mean: 10.0, sd: 1.2, min: 7.0, max: 13.0, eye_sd: 0.3}    # palpebral fissure
  eyelash_density: {mean: 1.0, sd: 0.25, min: 0.3, max: 1.8}
  mascara_probability: 0.1

pupil:
  # Baseline diameter while viewing the console screens (between ref's 3.1 bright and 4.9
  # dark means: the viewer is dim but the screens are lit).
  diameter_mm: {mean: 4.5, sd: 0.8, min: 2.5, max: 7.0, eye_sd: 0.1}

spectacles:
  # Thesis 5.2: four of the five control-study users wore glasses.
  fraction: 0.8
  power_diopters: {mean: -2.0, sd: 2.0, min: -8.0, max: 4.0, eye_sd: 0.25}  # mostly myopes
  vertex_distance_mm: {mean: 13.0, sd: 1.5, min: 10.0, max: 17.0}
  refractive_index: {min: 1.50, max: 1.67}       # CR-39 to high-index
  antireflection_coated_fraction: 0.5            # uncoated: Fresnel reflectance from the index
  antireflection_coated_reflectance: 0.01
  half_width_mm: {mean: 25.0, sd: 2.0, min: 20.0, max: 30.0}
  half_height_mm: {mean: 17.0, sd: 2.0, min: 13.0, max: 22.0}
  center_offset_mm: {mean: 0.0, sd: 1.5, min: -4.0, max: 4.0}  # per axis (x, y), per eye

seating:
  interpupillary_distance_mm: {mean: 63.4, sd: 3.6, min: 54.0, max: 74.0}  # adult IPD
  # Where the forehead sits in the foam rest, common to both eyes (head frame).
  offset_x_mm: {mean: 0.0, sd: 1.5, min: -4.0, max: 4.0}
  offset_y_mm: {mean: 0.0, sd: 1.5, min: -4.0, max: 4.0}
  offset_z_mm: {mean: 0.0, sd: 2.0, min: -5.0, max: 5.0}

depth_perception:
  # Thesis 4.6: users' depth errors 6.20 +- 3.60 mm. A systematic bias of sd 6 mm plus trial
  # noise of about 3 mm gives a mean absolute error of about 6 mm.
  bias_mm: {mean: 0.0, sd: 6.0, min: -20.0, max: 20.0}
  noise_sd_mm: {mean: 3.0, sd: 1.0, min: 0.5, max: 8.0}

behaviour:
  saccade:
    # Main sequence V = vmax (1 - exp(-A / C)), D = intercept + slope A. C = 7 deg (not 15)
    # so that the peak velocity is consistent with the 21 ms + 2.2 ms/deg duration; the
    # loader rejects inconsistent pairs (see sim/participant/main_sequence.h).
    vmax_deg_s: 500.0                 # thesis 2.1.2: up to about 500 deg/s
    amplitude_constant_deg: 7.0
    duration_intercept_s: 0.021
    duration_slope_s_per_deg: 0.0022
    # A participant's speed factor scales peak velocities up and durations down together.
    speed_factor: {mean: 1.0, sd: 0.07, min: 0.85, max: 1.15}
    latency_mean_s: {mean: 0.20, sd: 0.025, min: 0.14, max: 0.26}  # thesis 2.1.2: 100-300 ms
    latency_sd_s: 0.035
    latency_range_s: [0.10, 0.30]
    gain_mean: {mean: 0.94, sd: 0.02, min: 0.88, max: 1.0}          # slight undershoot
    gain_sd: 0.04
    landing_scatter_fraction: 0.04
    corrective_threshold_deg: 0.5
    corrective_latency_s: {mean: 0.15, sd: 0.025, min: 0.1, max: 0.22}
    min_intersaccadic_s: 0.1
  fixation:
    drift_deg_per_sqrt_s: {mean: 0.10, sd: 0.03, min: 0.03, max: 0.2}
    drift_time_constant_s: {mean: 1.5, sd: 0.4, min: 0.5, max: 3.0}
    tremor_rms_deg: {mean: 0.01, sd: 0.003, min: 0.003, max: 0.02}   # about 30-40 arcsec
    microsaccade_rate_hz: {mean: 1.2, sd: 0.4, min: 0.3, max: 2.5}
    microsaccade_scatter_deg: 0.08
    microsaccade_refractory_s: 0.2
  blink:
    rate_per_min: {mean: 15.0, sd: 3.0, min: 10.0, max: 20.0}        # ref: 10-20 per minute
    duration_s: {mean: 0.2, sd: 0.04, min: 0.12, max: 0.32}          # participant's mean
    duration_sd_s: 0.04                                             # blink to blink
    duration_range_s: [0.1, 0.4]                                    # ref: 100-400 ms
    min_interval_s: 1.0
    closing_fraction: 0.3
    closed_fraction: 0.1
    gaze_dip_deg: 2.0
  head_slip:
    # Slow slip inside the foam headrest, Ornstein-Uhlenbeck per axis; z (pressing into or
    # backing off the rest, i.e. towards/away from the eye cameras) is the most compliant.
    sd_x_mm: {mean: 0.6, sd: 0.2, min: 0.1, max: 1.5}
    sd_y_mm: {mean: 0.6, sd: 0.2, min: 0.1, max: 1.5}
    sd_z_mm: {mean: 1.2, sd: 0.4, min: 0.2, max: 3.0}
    time_constant_s: {mean: 8.0, sd: 2.5, min: 3.0, max: 20.0}
    yaw_sd_deg: {mean: 0.3, sd: 0.1, min: 0.0, max: 0.8}
  pupil:
    hippus_sd_mm: {mean: 0.15, sd: 0.05, min: 0.02, max: 0.3}
    hippus_time_constant_s: 1.0
  look_away:
    probability_per_target: {mean: 0.05, sd: 0.03, min: 0.0, max: 0.15}
    duration_range_s: [0.3, 1.0]
    margin_fraction_range: [0.1, 0.35]
