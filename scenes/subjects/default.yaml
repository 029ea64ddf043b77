# Default subject: a typical adult eye (values from /work/shared/spec/reference.md).
# Every field is required here; other subject files may `extends: default.yaml` and override
# only what differs. Lengths mm, angles deg. Side-dependent quantities (kappa, pupil shift) are
# given as nasal-positive and mirrored per eye by the renderer.

name: default

cornea:
  radius_mm: 7.8                   # anterior apex radius (Le Grand)
  asphericity_q: 0.0               # sphere (the thesis assumes a spherical cornea, 3.1)
  # Single effective index behind the cornea at the 850-890 nm LED wavelength. The keratometric
  # 1.3375 is a visible-light value; the aqueous drops from 1.336 (visible) to about 1.330 at
  # 850 nm (reference.md), so the near-IR effective index is about 1.3375 - 0.006 = 1.3315.
  refractive_index: 1.3315
  center_to_rotation_mm: 5.3       # D (Guestrin & Eizenman)

pupil:
  center_to_cornea_center_mm: 4.2  # K (Guestrin & Eizenman)
  shift_mm_per_mm: 0.03            # nasal shift of the pupil centre per mm of diameter

globe:
  eyeball_radius_mm: 12.0
  iris_radius_mm: 5.9              # visible iris diameter 11.8

kappa:
  horizontal_deg: 5.0              # nasal
  vertical_deg: 1.5                # up

appearance:                        # near-IR reflectances
  iris_albedo: 0.45
  sclera_albedo: 0.75
  skin_albedo: 0.60
  pupil_albedo: 0.02               # dark pupil (LEDs off the camera axis)

lids:
  aperture_mm: 10.0                # open palpebral fissure at primary gaze
  eyelash_density: 1.0
  mascara: false
  # Optional shape fields (renderer defaults if absent, sim/eye/eye_types.h):
  upper_fraction: 0.45             # part of the fissure above the eye centre
  upper_follow: 0.9                # upper-lid travel per unit of vertical gaze
  lower_follow: 0.4
  palpebral_half_width_mm: 12.0    # eye centre to canthus

texture_seed: 1
