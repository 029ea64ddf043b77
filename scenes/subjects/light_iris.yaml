# Light (blue) iris: bright in near IR, high pupil/iris contrast, lighter skin.
extends: default.yaml
name: light_iris
texture_seed: 6
appearance:
  iris_albedo: 0.60
  skin_albedo: 0.68
