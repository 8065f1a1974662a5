#!/usr/bin/env python3
"""Generates the held-out set and checks it: it covers what issue 22 asks (30 cases or more,
every named effect, pairs, triples, nulls, five or more kinds of physics outside the table,
magnitudes none of the catalogue's, names that say nothing of the effect); each recording
shows its named effects as check_generated.py checks them; and each kind of physics outside the
table is visible against the nominal prediction and is what the generator says it is:
- raw: the residual (measured - predicted from the encoder poses, beams up to 7.5 m) is not
  nominal (median within 1.5 mm, robust sd 11.1 mm within 1.5 mm, outliers over 6 cm under
  0.5 %), and a smooth function of its expected variable (binned means: per beam, per scan for
  time, 40 quantile bins otherwise) explains at least 5 % of its variance (axes_not_square: its
  outliers, at depth edges, at least three times as frequent over the far half of the x
  travel as over the near half);
- put back: with the model of outside.py applied to the prediction (the carriage moved, the
  beams turned, the range error added) the residual is nominal again;
- nulls: away from depth edges (a beam whose neighbour's prediction is 6 cm away: encoder
  noise flips it between surfaces, and a static scan repeats that on the same beams) and
  grazing hits (incidence over 75 deg, where the encoder noise is magnified and bent) the
  residual is nominal and no variable explains more than 2.5 % of it (the encoder noise alone,
  common to a scan's beams, gives time_s 1-1.5 %); the explained shares above leave such beams
  out too.
The prediction is the generator's own ray caster (cross_check_examples.py validates it
against recordings from outside the project).

Usage: check_held_out.py --out DIR [--seed N] [--no-generate]
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_generated  # noqa: E402
import cross_check_examples as cross  # noqa: E402
from truthgen import catalogue, geometry, held_out, incidence, outside, raycast  # noqa: E402

FAR_M = 7.5
MIN_EXPLAINED = 0.05
MAX_NULL_EXPLAINED = 0.025
GRAZING_DEG = 75.0
NOMINAL_SD_M = 0.0111
VARIABLES = ("range_m", "beam", "time_s", "incidence_deg", "x", "y")


def predict(meta, scene, gantry, scan_t, angles=None, want_incidence=False):
    """Ranges (and incidence, deg) predicted from the encoder poses, optionally along other
    beam angles (rad)."""
    sensor = meta["sensor"]
    enc = np.stack([np.interp(scan_t, gantry[:, 0], gantry[:, 7 + k]) for k in range(6)], axis=1)
    if angles is None:
        angles = geometry.beam_angles_rad(sensor["fov_deg"], sensor["res_deg"])
    d_s = np.stack([np.sin(angles), -np.cos(angles), np.zeros_like(angles)], axis=1)
    R_cs = geometry.rotation(*sensor["mount"]["rpy"])
    origin, directions = geometry.sensor_rays_world(enc, sensor["mount"]["xyz"], R_cs, d_s)
    m, n = directions.shape[:2]
    O, D = np.repeat(origin, n, axis=0), directions.reshape(-1, 3)
    u = np.ones((len(O), len(scene.get("foliage", []))))
    t, surface = raycast.first_hit(scene, O, D, u)
    inc = incidence.incidence_deg(scene, O, D, t, surface).reshape(m, n) if want_incidence else None
    return t.reshape(m, n), inc


class Recording:
    """One held-out recording read back, its prediction and its usable beams."""

    def __init__(self, directory):
        self.meta, self.scene, self.gantry, scans = cross.load_recording(directory)
        self.unit_m = {"mm": 0.001, "cm": 0.01}[self.meta["sensor"]["units"]]
        self.t = scans[:, 0]
        self.measured = scans[:, 1:] * self.unit_m
        self.predicted, self.incidence = predict(self.meta, self.scene, self.gantry, self.t,
                                                 want_incidence=True)
        bare = dict(self.scene, foliage=[])
        self.usable = ~(predict(self.meta, bare, self.gantry, self.t)[0] > self.predicted + 1e-6)
        self.enc = np.stack([np.interp(self.t, self.gantry[:, 0], self.gantry[:, 7 + k])
                             for k in range(6)], axis=1)

        # Beams beside a depth edge (a neighbour's prediction 6 cm away): encoder noise flips
        # them between surfaces, which a static scan repeats on the same beams every time.
        step = np.abs(np.diff(np.where(np.isfinite(self.predicted), self.predicted, 99.0),
                              axis=1)) > 0.06
        edge = np.zeros_like(step[:, :1])
        self.edge = np.concatenate([step, edge], axis=1) | np.concatenate([edge, step], axis=1)

    def mask(self, predicted):
        return (self.usable & (predicted < FAR_M) & (self.measured > 0) & ~self.edge
                & (self.incidence <= GRAZING_DEG))

    def variable(self, name):
        shape = self.measured.shape
        if name == "range_m":
            return self.predicted
        if name == "beam":
            return np.broadcast_to(np.arange(shape[1])[None, :], shape)
        if name == "time_s":
            return np.broadcast_to(self.t[:, None], shape)
        if name == "incidence_deg":
            return self.incidence
        k = {"x": 0, "y": 1, "z": 2}[name]
        return np.broadcast_to(self.enc[:, k:k + 1], shape)


def nominal(residual, unit_m):
    """(text, ok) the nominal model's residual: median, robust sd, outliers."""
    med = float(np.median(residual))
    sd = 1.4826 * float(np.median(np.abs(residual - med)))
    out = float(np.mean(np.abs(residual) > 0.06))
    want = np.hypot(NOMINAL_SD_M, unit_m / np.sqrt(12.0))
    ok = abs(med) <= 0.0015 and abs(sd - want) <= 0.0015 and out <= 0.005
    return f"median {med * 1e3:+.2f} mm, robust sd {sd * 1e3:.2f} mm, outliers {out:.4f}", ok


def explained(residual, values, name):
    """Share of the residual's variance (inside +-0.25 m) that binned means of one variable
    explain."""
    keep = np.abs(residual) < 0.25
    r, v = residual[keep], values[keep]
    if name == "beam":
        bins = v.astype(int)
    elif name == "time_s":
        bins = np.unique(v, return_inverse=True)[1]
    else:
        edges = np.unique(np.quantile(v, np.linspace(0, 1, 41)))
        bins = np.clip(np.searchsorted(edges, v, side="right") - 1, 0, len(edges) - 2)
    counts = np.bincount(bins)
    means = np.bincount(bins, r) / np.maximum(counts, 1)
    total = np.var(r)
    return float(np.sum(counts * (means - r.mean()) ** 2) / len(r) / total) if total > 0 else 0.0


def put_back(rec, hidden):
    """The residual with the outside physics applied to the prediction."""
    gantry = rec.gantry.copy()
    enc = gantry[:, 7:13]
    gantry[:, 7:13] = outside.true_poses(hidden, gantry[:, 0], enc, gantry[0, 1])
    sensor = rec.meta["sensor"]
    angles = outside.beam_angles(hidden, geometry.beam_angles_rad(sensor["fov_deg"],
                                                                  sensor["res_deg"]))
    predicted, inc = predict(rec.meta, rec.scene, gantry, rec.t, angles,
                             outside.needs_incidence(hidden))
    err = outside.range_error(hidden, predicted, rec.t, inc)
    if err is not None:
        predicted = predicted + err
    m = rec.mask(predicted)
    return (rec.measured - predicted)[m]


def outside_checks(answer, rec):
    """(what, ok): each kind outside the table is visible and is what it says it is."""
    hidden = [dict(o["params"], name=o["name"]) for o in answer["outside"]]
    m = rec.mask(rec.predicted)
    raw = (rec.measured - rec.predicted)[m]
    text, ok = nominal(raw, rec.unit_m)
    checks = [(f"raw residual {text}", not ok)]
    for o in answer["outside"]:
        if o["name"] == "axes_not_square":
            travel = np.abs(rec.enc[:, 0] - rec.gantry[0, 1])
            far = np.broadcast_to((travel > np.median(travel))[:, None], m.shape)
            res = rec.measured - rec.predicted
            near_out = np.mean(np.abs(res[m & ~far]) > 0.06)
            far_out = np.mean(np.abs(res[m & far]) > 0.06)
            checks.append((f"{o['name']}: outliers {near_out:.4f} over the near half of the x "
                           f"travel, {far_out:.4f} over the far half", far_out >= 3 * near_out
                           and far_out >= 0.008))
            continue
        var = o["expected_variables"][0]
        f = explained(raw, rec.variable(var)[m], var)
        checks.append((f"{o['name']}: {var} explains {f:.3f} of the residual variance",
                       f >= MIN_EXPLAINED))
    if not answer["effects"]:
        text, ok = nominal(put_back(rec, hidden), rec.unit_m)
        checks.append((f"the model put back: {text}", ok))
    return checks


def null_checks(rec):
    m = rec.mask(rec.predicted)
    raw = (rec.measured - rec.predicted)[m]
    text, ok = nominal(raw, rec.unit_m)
    checks = [(f"scans nominal away from depth edges: {text}", ok)]
    shares = {v: explained(raw, rec.variable(v)[m], v) for v in VARIABLES}
    worst = max(shares, key=shares.get)
    return checks + [(f"no variable explains the residual: at most {shares[worst]:.4f} ({worst})",
                      shares[worst] <= MAX_NULL_EXPLAINED)]


def coverage(cases):
    """(what, ok) the set covers what issue 22 asks of it."""
    named = [n for c in cases for n in (e["name"] for e in c.effects)]
    kinds = {o["name"] for c in cases for o in c.outside}
    tuned = {json.dumps({k: v for k, v in e.items()}, sort_keys=True)
             for c in catalogue.build() for e in c.effects}
    reused = [c.name for c in cases for e in c.effects if json.dumps(e, sort_keys=True) in tuned]
    words = set(held_out.SCENE_WHAT) | set(held_out.MOTION_WHAT) | {"urbanb", "cm"}
    telling = [c.name for c in cases
               if not re.fullmatch(r"h\d\d", c.name.split("-")[0])
               or not set(c.name.split("-")[1:]) <= words]
    checks = [(f"{len(cases)} cases", len(cases) >= 30)]
    checks += [(f"{name}: in {named.count(name)} case(s)", named.count(name) >= 1)
               for name in check_generated.EFFECTS]
    checks.append((f"{sum(len(c.effects) == 2 for c in cases)} cases hide two named effects",
                   sum(len(c.effects) == 2 for c in cases) >= 4))
    checks.append((f"{sum(len(c.effects) == 3 for c in cases)} cases hide three",
                   sum(len(c.effects) == 3 for c in cases) >= 3))
    checks.append((f"{sum(not c.effects and not c.outside for c in cases)} cases hide nothing",
                   sum(not c.effects and not c.outside for c in cases) >= 4))
    checks.append((f"{len(kinds)} kinds of physics outside the table", len(kinds) >= 5))
    checks.append((f"effects with the catalogue's very values: {reused or 'none'}", not reused))
    checks.append((f"names that say more than number, scene and motion: {telling or 'none'}",
                   not telling))
    return checks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True)
    parser.add_argument("--seed", type=int, default=held_out.MASTER_SEED)
    parser.add_argument("--no-generate", action="store_true")
    args = parser.parse_args()
    if not args.no_generate:
        subprocess.run([sys.executable, os.path.join(HERE, "truth_generator.py"), "--out",
                        args.out, "--set", "held-out", "--seed", str(args.seed), "--all"],
                       check=True, stdout=subprocess.DEVNULL)
    failures = 0
    for what, ok in coverage(held_out.build(args.seed)):
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} held-out set: {what}")
    answers_dir = os.path.join(args.out, "answers")
    answers = [json.load(open(os.path.join(answers_dir, f)))
               for f in sorted(os.listdir(answers_dir))]
    for answer in answers:
        directory = os.path.join(args.out, answer["recording"])
        checks = []
        # The named effects as check_generated.py sees them; where the scans also hide physics
        # outside the table, or nothing (static scans repeat their edge beams), its
        # nominal-scans check gives way to this file's.
        signatures = check_generated.signatures(answer, check_generated.Residuals(directory))
        if answer.get("outside") or not answer["effects"]:
            signatures = [c for c in signatures if not c[0].startswith("scans nominal")]
        checks += signatures
        if answer.get("outside"):
            checks += outside_checks(answer, Recording(directory))
        elif not answer["effects"]:
            checks += null_checks(Recording(directory))
        for what, ok in checks:
            failures += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {answer['case']}: {what}")
    print(f"{len(answers)} held-out recordings: {failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
