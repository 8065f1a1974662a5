# A direct gantry path: the downward-looking LMS200 2.1 m above the floor sweeps the mock
# urban scene along x, steps over in y and sweeps back (world frame W, metres).
name: rig-sweep
kind: rig_sweep
seed: 7
notes: lawnmower pass over the mock urban scene at 0.35 m/s
scene: urban.json
sensor:
  fov_deg: 180
  res_deg: 0.5
  units: mm
  max_range_m: 8.0
  mount: {xyz: [0, 0, 0], rpy_deg: [0, 90, 0]}   # downward looking (spec default)
rig:
  clock: accelerated     # the built-in emulator; a real rig adds host and port
  rate_hz: 100
path:
  start: {xyz: [0.6, 1.6, 2.1]}
  acceleration: 0.5      # m/s^2 along the path
  hold_s: 0.5
  waypoints:
    - {xyz: [5.2, 1.6, 2.1], speed: 0.35}
    - {xyz: [5.2, 3.6, 2.1], speed: 0.30, hold_s: 0.5}
    - {xyz: [0.6, 3.6, 2.1], speed: 0.35, hold_s: 0.5}
