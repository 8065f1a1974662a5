# The nominal model of the interchange contract, section 5 (docs/recording-format.md): what `sistr diagnose`
# compares a recording against unless `--model FILE` names another file of this form.
# Every key is optional; a missing key keeps the value shown here (the spec's).
range:
  sd_m: 0.0111        # clear-air LMS200 noise (seed paper: sd 1.11 cm at 3 m), Gaussian
  bias_m: 0.0         # no bias; readings rounded half-up to the sensor's unit
gantry:
  encoder_sd_m: 0.001     # x, y, z
  encoder_sd_rad: 0.001   # roll, pitch, yaw
  # Table 1 of the seed paper: a commanded speed below an axis's minimum does not move it.
  min_speed_mps: {x: 0.012, y: 0.019, z: 0.021}
  max_speed_mps: {x: 0.61, y: 0.61, z: 0.61}
# How diagnose decides (not physics).
diagnose:
  outlier_fraction: 1.0e-4   # isolated readings anywhere in [0, max range] the model tolerates
  min_delta_bic: -100        # an effect is reported only when it lowers BIC by more than this
  max_effects: 4             # effects named at most (greedy selection stops earlier)
  # The smallest effect named: below these a BIC gain is model detail, not physics.
  min_effect:
    bias_m: 0.003
    scale: 0.001
    drift_amplitude_m: 0.005
    noise_ratio: 0.1          # |sd / nominal sd - 1|
    latency_s: 0.012          # more than one 100 Hz rig sample: below it the data do not resolve it
    misalignment_rad: 0.0035  # 0.2 deg, largest of roll, pitch, yaw
    divergence_rad: 0.002
    lag_time_constant_s: 0.02
    speed_ratio: 0.1          # velocity_limit 10 % below the commanded speed, stiction above the minimum
    half_angle_deg: 2.0
