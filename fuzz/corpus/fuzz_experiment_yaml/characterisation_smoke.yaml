# The seed paper's obscurant characterisation in smoke (section 3.3, Fig. 6): the same set-up
# as characterisation_clear.yaml with the enclosure filled with zinc-chloride smoke of about
# 15 m visibility (20 % of a #3C candle, after some dissipation).
name: characterisation-smoke
kind: rig_sweep
seed: 2
notes: white sheet 3 m ahead of the middle beam, smoke of about 15 m visibility, 500 samples
scene: sheet.json
scans: 500
obscurant:
  type: uniform
  visibility_m: 15.0
sensor:
  fov_deg: 180
  res_deg: 0.5
  units: mm
  max_range_m: 8.0
  mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 14.0
  waypoints: []
