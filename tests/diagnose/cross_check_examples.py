#!/usr/bin/env python3
"""Cross-checks the truth generator's frames, beams and ray caster against recordings written
by another independent implementation (shared/examples/independent): predicting each beam from
the encoder pose at the scan time must leave residuals of the nominal model (noise sd 0.0111 m,
no bias) and the same no-return pattern. Disagreement means one of the two readings of the
spec is wrong.

Usage: cross_check_examples.py EXAMPLES_DIR   (exit 0 when every example agrees)
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from truthgen import geometry, raycast  # noqa: E402

# Beams up to 4 m, where encoder noise (1 mm, 1 mrad) moves the predicted hit by little: the
# robust sd (1.4826 MAD) must be the range noise 0.0111 m within 1.5 mm and the median within
# 1.5 mm (no bias). Near depth edges the encoder noise flips a beam between two surfaces: such
# outliers (> 6 cm) must stay rare.
NEAR_M = 4.0
NOMINAL_SD_M = 0.0111
SD_SLACK_M = 0.0015
MAX_ABS_MEDIAN_M = 0.0015
MAX_OUTLIER_FRACTION = 0.002
MIN_RETURN_AGREEMENT = 0.995


def load_recording(directory):
    meta = json.load(open(os.path.join(directory, "recording.json")))
    scene = meta["scene"]
    if isinstance(scene, str):
        scene = json.load(open(os.path.join(directory, scene)))
    gantry = np.loadtxt(os.path.join(directory, "gantry.csv"), delimiter=",", skiprows=1)
    scans = np.loadtxt(os.path.join(directory, "scans.csv"), delimiter=",", skiprows=1)
    return meta, scene, gantry, scans


def predict(meta, scene, gantry, scan_t):
    sensor = meta["sensor"]
    enc = np.stack([np.interp(scan_t, gantry[:, 0], gantry[:, 7 + k]) for k in range(6)], axis=1)
    mount = sensor["mount"]
    R_cs = geometry.rotation(*mount["rpy"])
    d_s = geometry.beam_directions_sensor(sensor["fov_deg"], sensor["res_deg"])
    origin, directions = geometry.sensor_rays_world(enc, mount["xyz"], R_cs, d_s)
    n_scans, n_beams = directions.shape[:2]
    O = np.repeat(origin, n_beams, axis=0)
    D = directions.reshape(-1, 3)
    u = np.ones((len(O), len(scene.get("foliage", []))))  # examples carry no foliage
    return raycast.first_hit(scene, O, D, u)[0].reshape(n_scans, n_beams)


def check(directory):
    meta, scene, gantry, scans = load_recording(directory)
    unit_m = {"mm": 0.001, "cm": 0.01}[meta["sensor"]["units"]]
    max_range = meta["sensor"]["max_range_m"]
    true_m = predict(meta, scene, gantry, scans[:, 0])
    measured_m = scans[:, 1:] * unit_m
    predicted_return = true_m < max_range - 0.05
    clearly_none = true_m > max_range + 0.05
    measured_return = measured_m > 0
    decided = predicted_return | clearly_none
    agreement = np.mean(predicted_return[decided] == measured_return[decided])
    near = predicted_return & measured_return & (true_m < NEAR_M)
    residual = measured_m[near] - true_m[near]
    median = np.median(residual)
    robust_sd = 1.4826 * np.median(np.abs(residual - median))
    outliers = np.mean(np.abs(residual) > 0.06)
    ok = (agreement >= MIN_RETURN_AGREEMENT and abs(median) <= MAX_ABS_MEDIAN_M
          and abs(robust_sd - NOMINAL_SD_M) <= SD_SLACK_M and outliers <= MAX_OUTLIER_FRACTION)
    print(f"{'ok  ' if ok else 'FAIL'} {os.path.basename(directory)}: {near.sum()} returns "
          f"under {NEAR_M} m, residual median {median * 1000:+.2f} mm, robust sd "
          f"{robust_sd * 1000:.2f} mm (nominal {NOMINAL_SD_M * 1000:.1f}), "
          f"outliers {outliers:.5f}, "
          f"return pattern agreement {agreement:.4f}")
    return ok


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    dirs = sorted(os.path.join(root, d) for d in os.listdir(root)
                  if os.path.isfile(os.path.join(root, d, "recording.json")))
    if not dirs:
        sys.exit(f"{root}: no recording directories")
    results = [check(d) for d in dirs]
    sys.exit(0 if all(results) else 1)


if __name__ == "__main__":
    main()
