# Mascara and dark lid margins: dark, dense lashes that compete with the pupil for the
# darkest pixels (a classic distractor for threshold and gradient pupil detectors).
extends: default.yaml
name: mascara
texture_seed: 4
lids:
  eyelash_density: 2.0
  mascara: true
