# The recording sistr_bench_diagnose diagnoses: ten minutes of lawnmower passes over the mock
# urban scene (37.5 scans/s x 361 beams, about 8 million ranges; 100 Hz gantry), no effect hidden.
# Make it with: sistr run bench/data/diagnose_10min.yaml --out /tmp/diagnose-10min --no-store
name: diagnose-10min
kind: rig_sweep
seed: 17
scene: ../../experiments/scenes/sistr_mock_urban.json
sensor: {fov_deg: 180, res_deg: 0.5, units: mm, max_range_m: 8.0, mount: {xyz: [0, 0, 0], rpy_deg: [0, 90, 0]}}
rig: {clock: accelerated, rate_hz: 100}
path:
  start: {xyz: [0.6, 1.6, 2.1]}
  acceleration: 0.5
  hold_s: 0.5
  waypoints:
    - repeat: 14
      steps:
        - {xyz: [5.2, 1.6, 2.1], speed: 0.35}
        - {xyz: [5.2, 3.6, 2.1], speed: 0.30, hold_s: 0.5}
        - {xyz: [0.6, 3.6, 2.1], speed: 0.35, hold_s: 0.5}
        - {xyz: [0.6, 1.6, 2.1], speed: 0.30, hold_s: 0.5}
