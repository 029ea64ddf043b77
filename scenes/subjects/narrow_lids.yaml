# Narrow palpebral fissure (e.g. hooded or tired lids): the upper lid covers the top of the
# pupil at primary gaze and more when looking down.
extends: default.yaml
name: narrow_lids
texture_seed: 3
lids:
  aperture_mm: 6.5
  eyelash_density: 1.4
  upper_fraction: 0.35             # the hooded upper lid sits lower over the eye centre
  upper_follow: 1.0                # and follows downward gaze fully
