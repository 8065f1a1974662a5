# The seed paper's obscurant characterisation (section 3.3, Fig. 6), clear air: the LMS200,
# level, 3 m from a sheet of white paper on its middle beam; 500 scans recorded.
name: characterisation-clear
kind: rig_sweep
seed: 1
notes: white sheet 3 m ahead of the middle beam, clear air, 500 samples
scene: sheet.json
scans: 500
sensor:
  fov_deg: 180
  res_deg: 0.5
  units: mm
  max_range_m: 8.0
  mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}   # level: the middle beam along +x
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 14.0        # 500 scans at 37.5 Hz take 13.3 s
  waypoints: []
