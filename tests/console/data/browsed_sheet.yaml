# The characterisation sheet seen from 3 m, held still for 2 s (tests/cli's SheetExperimentYaml).
name: sheet
kind: rig_sweep
scene: ../../../experiments/scenes/characterisation_sheet.json
scans: 20
sensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 2.0
  waypoints: []
