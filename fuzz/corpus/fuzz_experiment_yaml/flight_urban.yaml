# An aircraft-model flight: the SR100 flies a survey pattern over an urban block 15 m up, then
# descends towards a landing area. The rig reproduces it at 1:10 scale (translations scaled,
# angles not), the block's centre at the middle of the SISTR enclosure.
name: flight-urban
kind: flight
seed: 11
notes: SR100 survey at 15 m over the mock urban block, 1:10 on the gantry
scene: urban.json   # what the simulated LMS200 sees (docs/scenes.md)
sensor:
  fov_deg: 180
  res_deg: 0.5
  units: mm
  max_range_m: 8.0
  mount: {xyz: [0, 0, 0], rpy_deg: [0, 90, 0]}
rig:
  clock: accelerated
  rate_hz: 100
flight:
  mode: waypoints
  # Where the aircraft was switched on (Drexel University, Philadelphia); positions are local to
  # it (x east, y north, z up) and aircraft.csv reports the track as lat/lon/height too.
  geodetic_origin: {lat_deg: 39.9566, lon_deg: -75.1887, height_m: 12.0}
  start: {xyz: [-16, -12, 15]}
  waypoints:
    - {xyz: [16, -12, 15], speed: 3.0}
    - {xyz: [16, 0, 15], speed: 3.0}
    - {xyz: [-16, 0, 15], speed: 3.0}
    - {xyz: [-16, 12, 15], speed: 3.0}
    - {xyz: [16, 12, 15], speed: 3.0}
    - {xyz: [0, 0, 11], speed: 2.5, hold_s: 2.0}
mapping:
  scale: 0.1
  offset: {xyz: [2.9, 2.7, 0.6]}   # local origin -> world; 15 m up -> z = 2.1 m
clip: true   # sub-minimum-speed creeps at waypoint arrivals are held and caught up (reported)
