# The seed paper's field test (section 5, Fig. 8) on the rig: the LMS200 looks down from 2.5 m
# and flies from a cluttered approach over a paved area ringed by bushes, once in clear air and
# once more with a smoke candle burning on the paved area 1.65 m to the right of the track, the
# rotor's downwash clearing a cone beneath the carriage. `sistr lz RECORDING --split-at-events`
# analyses each pass: per scan, the paper's flatness check beneath the aircraft; over the pass,
# the landing-zone map (docs/landing-zones.md).
name: field-smoke
kind: rig_sweep
seed: 8
notes: two passes over the paved area, clear air then a smoke candle with downwash clearing
scene: ../scenes/field_paved_area.json
sensor:
  fov_deg: 180
  res_deg: 0.5
  units: mm
  max_range_m: 8.0
  mount: {xyz: [0, 0, 0], rpy_deg: [0, 90, 0]}   # downward looking (spec default)
rig:
  clock: accelerated
  rate_hz: 100
path:
  start: {xyz: [0.5, 2.9, 2.5]}
  acceleration: 0.5
  hold_s: 0.5
  waypoints:
    # Pass 1, clear air: over the approach, hover above the landing area, on to its far side.
    - {xyz: [4.3, 2.9, 2.5], speed: 0.5, hold_s: 2.0}
    - {xyz: [5.3, 2.9, 2.5], speed: 0.5}
    - {xyz: [0.5, 2.9, 2.5], speed: 0.6}
    # Pass 2: a candle lit on the paved area near its edge. Outdoors the smoke blows away and only
    # the plume above the candle is dense; in the model's closed enclosure a small fraction
    # burnt (0.3 % of a #3C) keeps the well-mixed background thin (MOR about 900 m) while the
    # plume stays opaque for minutes. The downwash cone beneath the carriage thins what it holds.
    - obscurant:
        type: candle
        position: [4.3, 1.25, 0.0]
        candle_fraction: 0.003
        downwash: {half_angle_deg: 30, clearing: 0.9}
    - {hold_s: 1.0}
    - {xyz: [4.3, 2.9, 2.5], speed: 0.5, hold_s: 2.0}
    - {xyz: [5.3, 2.9, 2.5], speed: 0.5}
