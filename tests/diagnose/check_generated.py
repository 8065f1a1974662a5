#!/usr/bin/env python3
"""Generates the whole catalogue and checks it: the catalogue covers the vocabulary (every effect at least
twice with different values, at least 5 pairs, at least 4 null cases); and each recording shows
what its answer says, seen the way a diagnoser sees it (ranges against the nominal prediction
from the encoder poses, encoders against setpoints):
- null: residual median within 1.5 mm, robust sd the nominal 11.1 mm (with the unit's rounding)
  within 1.5 mm, outliers (> 6 cm; encoder noise flips edge beams) under 0.5 %, encoders within
  6 mm of the setpoints;
- range_bias: residual median = bias within 2 mm; range_scale: median of residual / range =
  scale within 0.002 (both: a straight line in range, each within those); noise_level: robust sd = sd_m within 12 %; warmup_drift: early residuals
  minus amplitude * exp(-t / tau) have median within 3 mm;
- pose_latency, mount_misalignment, mixed_pixels: outliers above 0.8 % (twice the most a null
  case shows);
- obscurant: at least 30 % of the beams in the smoke read 0.85-1.10 m where the floor or a
  target lies beyond 1.3 m, none outside it, none in the downwash-cleared sector (or no more than
  three times the share outside the smoke, which a latency's mispredicted edges give);
- servo_lag, velocity_limit, stiction: the named axis is 2 cm or more off its setpoint, the
  others within 6 mm.
The prediction uses the generator's ray caster, which cross_check_examples.py validates against
recordings from outside the project. Beams crossing foliage are left out (random by nature).
With --checker (the independent check-recording.py of the team's shared folder) every recording
must also pass it with --need-scans; --only-checker runs that conformance check alone on a
catalogue already generated.

Usage: check_generated.py --out DIR [--checker PATH/check-recording.py [--only-checker]] [--no-generate]
"""
import argparse
import json
import os
import subprocess
import sys
from collections import defaultdict

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cross_check_examples as cross  # noqa: E402
from truthgen import geometry  # noqa: E402

EFFECTS = ("obscurant", "downwash_clearing", "range_bias", "range_scale", "warmup_drift",
           "noise_level", "mount_misalignment", "pose_latency", "mixed_pixels", "servo_lag",
           "velocity_limit", "stiction")
NEAR_M = 4.0


class Residuals:
    """Measured minus predicted ranges of one recording, foliage-crossing beams left out."""

    def __init__(self, directory):
        meta, scene, self.gantry, scans = cross.load_recording(directory)
        self.unit_m = {"mm": 0.001, "cm": 0.01}[meta["sensor"]["units"]]
        self.t = scans[:, 0]
        self.measured = scans[:, 1:] * self.unit_m
        self.predicted = cross.predict(meta, scene, self.gantry, self.t)
        bare = dict(scene, foliage=[])
        crosses_foliage = cross.predict(meta, bare, self.gantry, self.t) > self.predicted + 1e-6
        self.usable = ~crosses_foliage
        self.both = self.usable & (self.predicted < NEAR_M) & (self.measured > 0)
        self.n_beams = scans.shape[1] - 1
        self.angles_deg = np.degrees(geometry.beam_angles_rad(meta["sensor"]["fov_deg"],
                                                              meta["sensor"]["res_deg"]))

    def residual(self, mask=None):
        m = self.both if mask is None else self.both & mask
        return (self.measured - self.predicted)[m]

    def robust_sd(self, mask=None):
        r = self.residual(mask)
        return 1.4826 * np.median(np.abs(r - np.median(r)))

    def outliers(self):
        return float(np.mean(np.abs(self.residual()) > 0.06))

    def encoder_offset_max(self):
        return np.abs(self.gantry[:, 7:10] - self.gantry[:, 1:4]).max(axis=0)


def signatures(answer, res):
    """(what, ok) checks that the recording shows its answer."""
    effects = {e["name"]: e["params"] for e in answer["effects"]}
    checks = []
    nominal_sd = np.hypot(0.0111, res.unit_m / np.sqrt(12.0))
    scans_clean = not (set(effects) & {"range_bias", "range_scale", "warmup_drift", "noise_level",
                                       "mount_misalignment", "pose_latency", "mixed_pixels",
                                       "obscurant"}) and not answer.get("outside")
    if scans_clean:
        med, sd, out = np.median(res.residual()), res.robust_sd(), res.outliers()
        checks.append((f"scans nominal: median {med * 1e3:+.2f} mm, sd {sd * 1e3:.2f} mm, "
                       f"outliers {out:.4f}",
                       abs(med) <= 0.0015 and abs(sd - nominal_sd) <= 0.0015 and out <= 0.005))
    axis_effect = next((p for n, p in effects.items()
                        if n in ("servo_lag", "velocity_limit", "stiction")), None)
    offset = res.encoder_offset_max()
    for k, axis in enumerate("xyz"):
        if axis_effect and axis_effect["axis"] == axis:
            checks.append((f"{axis} encoder up to {offset[k] * 1e3:.1f} mm off its setpoint",
                           offset[k] >= 0.02))
        else:
            checks.append((f"{axis} encoder within {offset[k] * 1e3:.1f} mm of its setpoint",
                           offset[k] <= 0.006))
    if "range_bias" in effects and not {"range_scale", "warmup_drift"} & set(effects):
        med = np.median(res.residual())
        checks.append((f"residual median {med * 1e3:+.2f} mm for bias "
                       f"{effects['range_bias']['bias_m'] * 1e3:+.1f} mm",
                       abs(med - effects["range_bias"]["bias_m"]) <= 0.002))
    if "range_scale" in effects and "range_bias" in effects:
        keep = res.both & (np.abs(res.measured - res.predicted) < 0.2)
        scale, bias = np.polyfit(res.predicted[keep], (res.measured - res.predicted)[keep], 1)
        want_s, want_b = effects["range_scale"]["scale"], effects["range_bias"]["bias_m"]
        checks.append((f"residual = {bias * 1e3:+.2f} mm + {scale:+.4f} range for bias "
                       f"{want_b * 1e3:+.1f} mm, scale {want_s:+.4f}",
                       abs(bias - want_b) <= 0.002 and abs(scale - want_s) <= 0.002))
    elif "range_scale" in effects:
        ratio = np.median((res.measured - res.predicted)[res.both] / res.predicted[res.both])
        checks.append((f"median residual/range {ratio:+.4f} for scale "
                       f"{effects['range_scale']['scale']:+.4f}",
                       abs(ratio - effects["range_scale"]["scale"]) <= 0.002))
    if "noise_level" in effects and "mount_misalignment" not in effects:
        sd = res.robust_sd()
        want = effects["noise_level"]["sd_m"]
        checks.append((f"robust sd {sd * 1e3:.2f} mm for {want * 1e3:.1f} mm",
                       abs(sd - want) <= 0.12 * want))
    if "warmup_drift" in effects:
        p = effects["warmup_drift"]
        early = (res.t < p["time_constant_s"])[:, None] & res.both
        r = (res.measured - res.predicted - p["amplitude_m"]
             * np.exp(-res.t / p["time_constant_s"])[:, None])[early]
        checks.append((f"early residuals minus the drift: median {np.median(r) * 1e3:+.2f} mm",
                       abs(np.median(r)) <= 0.003))
    for name in ("pose_latency", "mount_misalignment", "mixed_pixels"):
        if name in effects:
            out = res.outliers()
            checks.append((f"{name}: outliers {out:.4f}", out >= 0.008))
    if "obscurant" in effects:
        checks += _smoke_checks(effects, res)
    return checks


def _smoke_checks(effects, res):
    p = effects["obscurant"]
    in_time = (res.t >= p["t0"]) & (res.t <= p["t1"])
    beams = np.arange(res.n_beams)
    in_beams = (beams >= p["beam0"]) & (beams <= p["beam1"])
    clear = np.zeros(res.n_beams, bool)
    if "downwash_clearing" in effects:
        clear = np.abs(res.angles_deg - 90.0) <= effects["downwash_clearing"]["half_angle_deg"]
    far = res.usable & (res.predicted > 1.3)
    short = (res.measured >= 0.85) & (res.measured <= 1.10)
    smoke = in_time[:, None] & (in_beams & ~clear)[None, :] & far
    outside = ~(in_time[:, None] & in_beams[None, :]) & far
    cleared = in_time[:, None] & clear[None, :] & far
    checks = [(f"smoke: {short[smoke].mean():.3f} of its beams read ~1 m",
               short[smoke].mean() >= 0.3),
              (f"outside the smoke: {short[outside].mean():.4f} read ~1 m",
               short[outside].mean() <= 0.001)]
    if clear.any():
        # No more short beams than outside the smoke, where a latency's mispredicted depth
        # edges give some.
        checks.append((f"cleared sector: {short[cleared].mean():.4f} read ~1 m",
                       short[cleared].mean() <= max(0.001, 3 * short[outside].mean())))
    return checks


def coverage(answers):
    """(what, ok) checks that the catalogue covers the vocabulary."""
    values = defaultdict(set)
    pairs = nulls = 0
    for a in answers:
        nulls += not a["effects"] and not a.get("outside")
        pairs += len(a["effects"]) >= 2
        for e in a["effects"]:
            values[e["name"]].add(json.dumps(e["params"], sort_keys=True))
    checks = [(f"{name}: {len(values[name])} different settings", len(values[name]) >= 2)
              for name in EFFECTS]
    checks.append((f"{pairs} cases hide two effects", pairs >= 5))
    checks.append((f"{nulls} cases hide nothing", nulls >= 4))
    return checks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True)
    parser.add_argument("--checker", help="the independent tools/check-recording.py")
    parser.add_argument("--only-checker", action="store_true",
                        help="only the checker, on recordings already generated")
    parser.add_argument("--no-generate", action="store_true")
    args = parser.parse_args()
    if args.only_checker and not args.checker:
        parser.error("--only-checker needs --checker")
    if not args.no_generate and not args.only_checker:
        subprocess.run([sys.executable, os.path.join(HERE, "truth_generator.py"), "--out",
                        args.out, "--all"], check=True)
    answers_dir = os.path.join(args.out, "answers")
    answers = [json.load(open(os.path.join(answers_dir, f)))
               for f in sorted(os.listdir(answers_dir))]
    failures = 0
    for what, ok in ([] if args.only_checker else coverage(answers)):
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} catalogue: {what}")
    for answer in answers:
        directory = os.path.join(args.out, answer["recording"])
        checks = []
        if args.checker:
            result = subprocess.run([sys.executable, args.checker, directory, "--need-scans"],
                                    capture_output=True, text=True)
            checks.append((f"check-recording: {result.stdout.strip() or result.stderr.strip()}",
                           result.returncode == 0))
        if not args.only_checker:
            checks += signatures(answer, Residuals(directory))
        for what, ok in checks:
            failures += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {answer['case']}: {what}")
    print(f"{len(answers)} recordings: {failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
