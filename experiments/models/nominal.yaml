# The nominal model of the interchange contract, section 5 (docs/recording-format.md), and every
# threshold `sistr diagnose` decides with. This file is compiled into the program (the built-in
# model); `--model FILE` names a file of this form whose keys replace these one by one.
# Every key of a --model file is optional; a missing key keeps the value shown here.
range:
  sd_m: 0.0111        # clear-air LMS200 noise (seed paper: sd 1.11 cm at 3 m), Gaussian
  bias_m: 0.0         # no bias; readings rounded half-up to the sensor's unit
gantry:
  encoder_sd_m: 0.001     # x, y, z
  encoder_sd_rad: 0.001   # roll, pitch, yaw
  # Table 1 of the seed paper: a commanded speed below an axis's minimum does not move it.
  # (Its upper speed, 0.61 m/s, needs no key: the rig's planner clips every setpoint to it
  # before it is sent and recorded, so no recorded command exceeds it; a drive slower than its
  # setpoints is the velocity_limit effect.)
  min_speed_mps: {x: 0.012, y: 0.019, z: 0.021}
# How diagnose decides (not physics).
diagnose:
  min_duration_s: 2.0        # gantry data spanning less is refused: too short to decide
  min_scans: 20              # a recording with fewer scans is refused: too short to decide
  outlier_fraction: 1.0e-4   # isolated readings anywhere in [0, max range] the model tolerates
  min_delta_bic: -100        # an effect is reported only when it lowers BIC by more than this
  max_effects: 4             # effects named at most (greedy selection stops earlier)
  candidates_tried: 3        # per round, the best candidates (by estimated delta BIC) tried on
                             # the whole recording before the round gives up
  # The smallest effect named: below these a BIC gain is model detail, not physics.
  min_effect:
    bias_m: 0.003
    scale: 0.001
    drift_amplitude_m: 0.005
    drift_time_constant_fraction: 0.5  # a warmup_drift settling in this share of the recording
                                       # or more is a constant offset: range_bias's
    noise_ratio: 0.1          # |sd / nominal sd - 1|
    latency_s: 0.012          # more than one 100 Hz rig sample: below it the data do not resolve it
    misalignment_rad: 0.0035  # 0.2 deg, largest of roll, pitch, yaw
    divergence_rad: 0.002
    lag_time_constant_s: 0.02
    speed_ratio: 0.1          # velocity_limit 10 % below the commanded speed, stiction above the minimum
    stiction_margin_mps: 0.001  # and stiction at least this far above it (m/s or rad/s)
    half_angle_deg: 2.0
    empirical_rms_m: 0.003    # spec 6.1's fitted term: its rms over the region, as range_bias's
  # Where a recording departs (docs/diagnose.md, "Locate"): scans cut into blocks of time x beams.
  locate:
    block_beams: 8              # beams per block
    block_s: 1.0                # seconds of scans per block
    block_min_scans: 8          # scans per block at least (slow scan rates)
    improbable_nll: 6.5         # a reading is improbable beyond this -log density (~4.5 sigma)
    improbable_rate: 3.0e-4     # the rate of improbable readings the nominal model allows
    min_improbable: 4           # a block is flagged for improbable readings only with this many
    sigmas: 6.0                 # a block's improbable count, residual mean or spread departs at this
    spread_ratio: 2.5           # residual variance (in sd^2) below this is the pose model's detail
    min_residuals: 16           # residuals a block needs for the mean and spread tests
    min_blocks: 3               # fewer joined blocks are a local oddity of the scene, not a region,
    overwhelming_ratio: 3       # unless one of them has an improbable reading in this many or fewer
    short_sigmas: 5.0           # a reading this many range sd below the model's is short
    short_fraction: 0.2         # a region with more short or lost readings is described as such
    gantry_window_s: 0.5        # encoder residuals judged in windows of this length
    gantry_sigmas: 5.0          # a residual beyond this many encoder sd is off its setpoint
    gantry_min_beyond: 3        # a window with this many such residuals departs
    gantry_join_s: 1.0          # departing windows closer than this are one region
  # Where the effects can be found: the ranges the searches cover (a value outside is not found).
  search:
    smoke_min_fraction: 0.15    # a region whose readings are this share short or lost may be smoke
    smoke_margin_s: 3.0         # the smoke is fitted on the scans this far around its region
    latency_s: 0.3              # pose_latency searched within +-this of the current latency
    misalignment_rad: 0.06      # each mount angle searched within +-this of the current one
    lag_min_s: 0.003            # servo_lag time constants searched from this
    lag_max_s: 5.0              # to this
    velocity_min: 0.002         # velocity_limit searched from this (m/s or rad/s)
    velocity_over_command: 1.05  # to this times the fastest commanded speed
  # mixed_pixels is named only when the beams straddling an edge read between its surfaces:
  mixed_pixels:
    min_between_share: 0.25     # in this share of them at least (a real footprint: over half),
    between_margin_sd: 4.0      # counted this many range sd inside the surfaces,
    chance_factor: 3.0          # and this many times more often than the outliers would
    chance_extra: 10.0          # plus this many readings
  # Spec 6.1: an unexplained region whose strongest correlate explains at least this share of its
  # residual variance (held out) is modelled as an `empirical` term on that variable. 0.2: the
  # term is at least half the remaining noise's sd (f = a^2 / (a^2 + sd^2)); white noise scores
  # under 0.01 on the thousands of samples a region holds (docs/diagnose.md, section 6.1).
  empirical:
    min_explained_fraction: 0.2
  # Issue 22 part 1: an effect is named only where the recording can show it (docs/diagnose.md
  # section 4b gives each gate, its measurements and the catalogue cases that set it).
  identify:
    # noise_level: the residual must be noise. A pattern of rms a in noise sd explains
    # a^2 / (a^2 + sd^2) (held out); a pattern that alone would widen the noise by the smallest
    # noise_level named (10 %) explains 0.17. Below 0.1 nothing structured is left for a wider
    # noise to stand in for; white noise scores about 0.01.
    noise_max_explained_fraction: 0.1
    # range_bias, range_scale, warmup_drift: after the effect, the residual's smooth function of
    # its own variable (range_m; time_s) may explain no more than this share beyond what the
    # table's forms on that variable still could (a line in range; a constant and an exponential
    # settling in time): a shape the named form does not have is left to the empirical term.
    shape_max_excess_fraction: 0.1
    # mount_misalignment: after the mount, no smooth function of incidence_deg or range_m may
    # explain this share of the residual (an incidence or range law the mount only imitates).
    mount_max_explained_fraction: 0.2
    # pose_latency: the latency must move the prediction of this many samples of the fit subset
    # by this many range sd (motion across depth edges and slopes); a static or edge-free
    # recording moves none.
    latency_moved_sigmas: 3.0
    latency_min_moved: 100
    # ... counted only at scans where the carriage moves over the latency's span: the encoders,
    # averaged over this window about the scan and about the scan less the latency, differ by
    # this many sd of that difference on some axis (encoder noise alone moves edge beams too, and
    # a latency that merely re-times the noise improves a still recording's fit).
    latency_motion_window_s: 0.2
    latency_motion_sigmas: 4.0
    # mixed_pixels: a depth edge is a range step of this size between a footprint's rays, and
    # this many straddling beams of the fit subset must be on one (a slope is no edge).
    edge_step_m: 0.05
    mixed_min_edge_beams: 20
    # ... and the edge beams that misread must do so alike on both sides of the scan: a
    # footprint pulls an edge's two neighbours toward each other wherever the edge is, while a
    # scale error of the beam angles moves every line of sight outward (or inward), so each
    # misreads only toward the fan's end it is on. The asymmetry A = sum d w / sum |w| (d the
    # side read toward, w the beam's angle from the fan's middle) is 0 for a footprint and +-1
    # for an angle scale; a footprint is not named when |A| reaches this and is this many sd of
    # the symmetric null from 0.
    mixed_max_edge_asymmetry: 0.5
    mixed_edge_asymmetry_sigmas: 4.0
    # obscurant: smoke's short returns sit at the volume return near the sensor, far short of
    # the target (the catalogue's: 0.6-0.9 of its range short); a geometric offset moves the
    # readings a few per cent. The median short reading must be short by this share at least.
    smoke_min_shortfall: 0.3
    # stiction: where commands fall below the fitted v_min (and above the nominal one), the
    # encoders must not have moved: they made at most this share of the motion the model without
    # stiction predicts there, and that motion is this many encoder sd (else nothing shows it).
    stiction_max_moved_fraction: 0.5
    stiction_min_sigmas: 5.0
