"""Measured ranges from true ranges (recording-format.md section 5 and the section 6 effects).

measured = (1 + scale) * true + bias + amplitude * exp(-t / time_constant) + noise, with noise
Gaussian of sd 0.0111 m (or noise_level's sd_m), rounded half-up to the sensor's unit; a value
beyond max_range_m, or a beam that hits nothing, is 0. A smoke (soft) return carries its own
spread (the seed's 3.63 cm, which includes the sensor noise) and the calibration terms only.
The held-out set's range errors outside the table (outside.py) add to a hard return's range.
"""
import numpy as np

from . import obscurant as smoke

NOMINAL_RANGE_SD_M = 0.0111
UNIT_M = {"mm": 0.001, "cm": 0.01}


def measure(true_m, kind, soft_m, scan_t, effects, units, max_range_m, rng, extra_m=None):
    scale = effects.get("range_scale", {}).get("scale", 0.0)
    bias = effects.get("range_bias", {}).get("bias_m", 0.0)
    drift = effects.get("warmup_drift")
    sd = effects.get("noise_level", {}).get("sd_m", NOMINAL_RANGE_SD_M)
    offset = np.full(len(scan_t), bias)
    if drift:
        offset = offset + drift["amplitude_m"] * np.exp(-scan_t / drift["time_constant_s"])
    finite = np.isfinite(true_m)
    target = np.where(finite, true_m, 0.0)
    noisy = (1.0 + scale) * target + offset[:, None]
    if extra_m is not None:
        noisy = noisy + extra_m
    noisy = noisy + rng.normal(0.0, sd, true_m.shape)
    soft = (1.0 + scale) * soft_m + offset[:, None]
    measured = np.where(kind == smoke.SOFT, soft, noisy)
    unit = UNIT_M[units]
    counts = np.floor(measured / unit + 0.5)
    returned = (kind == smoke.SOFT) | ((kind == smoke.TARGET) & finite)
    returned &= (counts > 0) & (counts * unit <= max_range_m)
    return np.where(returned, counts, 0).astype(np.int64)
