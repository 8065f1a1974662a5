"""Physics outside the spec's table (section 6.1), invented for the held-out set.

None of these is one of the twelve named effects, and none is a named effect in disguise: each
leaves a residual the twelve cannot model, with structure along one variable that a diagnoser
may find (spec 6.1's correlates). They act in the generator's own physics, not on the written
numbers: the carriage really is elsewhere, the beam really points elsewhere, the sensor really
measures long. Models (params as in the case's `outside` entries):

- axes_not_square (k): the y rail is not square to x; as the carriage travels along x it truly
  moves sideways, y += k (x - x_ref), x_ref where it started. The encoders read the axes
  (they cannot see it); the scans are taken from where the carriage is.
- range_quadratic (c_per_m): the range error grows with the square of the range, + c R^2
  (a receiver whose timing walks with the echo's weakening).
- beam_periodic (amplitude_m, period_beams, phase_rad): a periodic error across the beams,
  + A sin(2 pi i / P + phase), i the beam index (a mirror facet or angular-encoder pattern).
- incidence_bias (b_m): a bias growing as the beam meets the surface more obliquely,
  + b (min(sec theta, SEC_CAP) - 1), theta the incidence angle (an elongated footprint whose
  echo centroid lies long).
- carriage_vibration (amplitude_m, frequency_hz, phase_rad): the carriage vibrates in z,
  z += A sin(2 pi f t + phase) at the true time; the encoders (at the axes' drives) do not see it.
- thermal_step (step_m, t_step_s): at t_step_s a heater switches and the range error steps by
  step_m, approached with THERMAL_TAU_S, + step (1 - exp(-(t - t_step) / tau)) after it.
- angle_scale (epsilon): the beam angles' scale is off, phi_true = 90 deg + (1 + eps) (phi - 90
  deg) (a mirror motor's encoder count per revolution); the range is true along that beam.
"""
import numpy as np

KINDS = ("axes_not_square", "range_quadratic", "beam_periodic", "incidence_bias",
         "carriage_vibration", "thermal_step", "angle_scale")
SEC_CAP = 5.0          # incidence_bias: at most 4 b beyond 78.5 deg
THERMAL_TAU_S = 0.5

# The variables of spec 6.1 along which each kind's residual has its structure: a diagnoser's
# strongest correlate (or empirical variable) must be one of them.
EXPECTED_VARIABLES = {
    "axes_not_square": ["x", "y"],
    "range_quadratic": ["range_m"],
    "beam_periodic": ["beam"],
    "incidence_bias": ["incidence_deg"],
    "carriage_vibration": ["time_s", "z"],
    "thermal_step": ["time_s"],
    "angle_scale": ["beam", "incidence_deg"],
}
WHY = {
    "axes_not_square": "the carriage is displaced sideways in proportion to x; the residual is "
                       "at depth edges across the scan line and grows along x",
    "range_quadratic": "the error is a function of range only, curved: no bias and scale fit it",
    "beam_periodic": "the error is a periodic function of the beam index",
    "incidence_bias": "the error depends on the angle at which the beam meets the surface",
    "carriage_vibration": "the error oscillates in time at a few Hz, coherent across a scan",
    "thermal_step": "the error steps once in time and stays",
    "angle_scale": "the beam angles are stretched about the middle beam: symmetric in beam",
}


def by_kind(outside):
    return {o["name"]: o for o in outside or []}


def true_poses(outside, t, poses, x_ref):
    """The carriage poses the scans are taken from, given the axes' true poses (M, 6)."""
    found = by_kind(outside)
    if not ({"axes_not_square", "carriage_vibration"} & set(found)):
        return poses
    poses = poses.copy()
    if "axes_not_square" in found:
        poses[:, 1] += found["axes_not_square"]["k"] * (poses[:, 0] - x_ref)
    if "carriage_vibration" in found:
        v = found["carriage_vibration"]
        poses[:, 2] += v["amplitude_m"] * np.sin(2 * np.pi * v["frequency_hz"] * t
                                                 + v["phase_rad"])
    return poses


def beam_angles(outside, angles_rad):
    """True beam angles (rad) for the nominal ones."""
    found = by_kind(outside)
    if "angle_scale" not in found:
        return angles_rad
    middle = np.pi / 2
    return middle + (1.0 + found["angle_scale"]["epsilon"]) * (angles_rad - middle)


def needs_incidence(outside):
    return "incidence_bias" in by_kind(outside)


def range_error(outside, true_m, t, incidence_deg=None):
    """Additive range error (M, N) in m on hard returns, or None when there is none."""
    found = by_kind(outside)
    terms = {"range_quadratic", "beam_periodic", "incidence_bias", "thermal_step"} & set(found)
    if not terms:
        return None
    err = np.zeros(true_m.shape)
    r = np.where(np.isfinite(true_m), true_m, 0.0)
    if "range_quadratic" in found:
        err += found["range_quadratic"]["c_per_m"] * r * r
    if "beam_periodic" in found:
        p = found["beam_periodic"]
        i = np.arange(true_m.shape[1])
        err += p["amplitude_m"] * np.sin(2 * np.pi * i / p["period_beams"] + p["phase_rad"])
    if "incidence_bias" in found:
        sec = 1.0 / np.maximum(np.cos(np.radians(incidence_deg)), 1.0 / SEC_CAP)
        err += found["incidence_bias"]["b_m"] * (sec - 1.0)
    if "thermal_step" in found:
        p = found["thermal_step"]
        after = np.maximum(t - p["t_step_s"], 0.0)
        err += (p["step_m"] * (1.0 - np.exp(-after / THERMAL_TAU_S)))[:, None]
    return err
