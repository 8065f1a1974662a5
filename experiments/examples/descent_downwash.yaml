# The seed paper's section 5 in the enclosure: the downward-looking LMS200 descends through smoke
# (uniform, visibility 10 m) while the rotor's downwash clears a cone beneath it. `sistr diagnose`
# of the recording names the obscurant and the downwash clearing.
name: descent-downwash
kind: rig_sweep
seed: 5
notes: descent from 3.0 m to 1.8 m at 0.1 m/s through smoke cleared beneath by downwash
scene: ../scenes/sistr_mock_urban.json
obscurant: {type: uniform, visibility_m: 10, downwash: {half_angle_deg: 25, clearing: 1.0}}
path:
  start: {xyz: [2.9, 1.2, 3.0]}
  hold_s: 1.0
  waypoints:
    - {xyz: [2.9, 1.2, 1.8], speed: 0.1, hold_s: 1.0}
