"""obscurant and downwash_clearing: smoke in the beams over a time span and a beam span.

Model (built on shared/reference/obscurant-physics.md; the constants are this generator's own):
- Extinction alpha = 3.912 / V (Koschmieder, 2 % contrast), V the visibility.
- The scanner sits in the plume (as in the seed's characterisation and under a rotor), so the
  smoke fills each beam from the sensor on. The plume is patchy: each beam of each scan sees a
  density factor m, log-normal with mean 1 and sigma_ln 0.5, independent between beams and scans.
- Volume (soft) return: its power peaks where the transmitter/receiver overlap completes, nearly
  independently of alpha (Hahner et al.), and scales with the backscatter beta ~ m / V. It
  crosses the detection threshold when m * V_BLIND / V >= 1; it is reported at a range drawn
  from N(0.965 m, 0.0363 m), the seed's blinded LMS200, when the target lies beyond that range.
  With V_BLIND = 20 m a mean-density plume blinds the sensor at V = 20 m: about 99 % of the
  beams at V = 5 m, 87 % at 10 m, 63 % at 15 m, 40 % at 20 m.
- Otherwise the hard target at range R returns, attenuated two ways by exp(-2 alpha m R): it is
  detected when (R_CLEAR / R)^2 exp(-2 alpha m R) >= 1, with R_CLEAR = 12 m the clear-air
  detection range (beyond max_range_m, so clear air is unchanged); else no return (0).
- downwash_clearing: beams within half_angle_deg of the middle beam are clear air inside the
  obscurant's span.
"""
import numpy as np

KOSCHMIEDER_CONTRAST = 3.912          # alpha = 3.912 / V (2 % contrast threshold)
DENSITY_SIGMA_LN = 0.5
BLINDING_VISIBILITY_M = 20.0
SOFT_RANGE_MEAN_M = 0.965             # seed paper: 96.5 cm in smoke of V ~ 15 m
SOFT_RANGE_SD_M = 0.0363              # seed paper: sd 3.63 cm
CLEAR_AIR_DETECTION_RANGE_M = 12.0

TARGET, SOFT, LOST = 0, 1, 2


def smoke_mask(scan_t, beam_angles_rad, obscurant, clearing):
    """(M, N) True where a beam of a scan is in smoke."""
    n = len(beam_angles_rad)
    in_time = (scan_t >= obscurant["t0"]) & (scan_t <= obscurant["t1"])
    beams = np.arange(n)
    in_beams = (beams >= obscurant["beam0"]) & (beams <= obscurant["beam1"])
    if clearing:
        off_middle_deg = np.abs(np.degrees(beam_angles_rad) - 90.0)
        in_beams &= off_middle_deg > clearing["half_angle_deg"]
    return in_time[:, None] & in_beams[None, :]


def apply(true_m, scan_t, beam_angles_rad, obscurant, clearing, rng):
    """Classifies each beam of each scan as TARGET (the true range stands), SOFT (smoke return at
    soft_m) or LOST (no return)."""
    kind = np.full(true_m.shape, TARGET)
    soft_m = np.zeros(true_m.shape)
    smoke = smoke_mask(scan_t, beam_angles_rad, obscurant, clearing)
    n = int(smoke.sum())
    visibility = obscurant["visibility_m"]
    alpha = KOSCHMIEDER_CONTRAST / visibility
    m = rng.lognormal(-0.5 * DENSITY_SIGMA_LN ** 2, DENSITY_SIGMA_LN, n)
    r_soft = rng.normal(SOFT_RANGE_MEAN_M, SOFT_RANGE_SD_M, n)
    target = true_m[smoke]
    blinded = (m * BLINDING_VISIBILITY_M / visibility >= 1.0) & (target > r_soft)
    with np.errstate(divide="ignore", over="ignore"):
        hard_power = (CLEAR_AIR_DETECTION_RANGE_M / target) ** 2 * np.exp(-2 * alpha * m * target)
    seen = np.isfinite(target) & (hard_power >= 1.0)
    kind[smoke] = np.where(blinded, SOFT, np.where(seen, TARGET, LOST))
    soft_m[smoke] = r_soft
    return kind, soft_m
