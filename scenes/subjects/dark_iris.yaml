# Dark brown iris: in near IR even dark irises reflect, but less, lowering pupil/iris contrast.
extends: default.yaml
name: dark_iris
texture_seed: 5
appearance:
  iris_albedo: 0.25
  skin_albedo: 0.50
