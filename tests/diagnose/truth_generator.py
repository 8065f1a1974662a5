#!/usr/bin/env python3
"""Independent truth generator for `sistr diagnose` (issue 5).

Writes, for each case of the catalogue, a recording DIR/NAME/ (recording.json, gantry.csv,
scans.csv, scene.json) that follows the nominal model of recording-format.md section 5 except
for the effects of section 6 it hides, and the answer DIR/answers/NAME.json (outside the
recording, so a diagnoser is never told). Shares no code with the project: written from the
spec and shared/reference/obscurant-physics.md alone. See README.md beside this file.
--set held-out writes the held-out set instead (truthgen/held_out.py: cases drawn from a master
seed, --seed to draw another set), which the diagnoser is scored on and never tuned on.

Usage: truth_generator.py --out DIR [--set tuning|held-out [--seed N]] [--case NAME ... | --all]
                          [--answers-only]
       truth_generator.py [--set ...] --list
"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from truthgen import answers, catalogue, held_out, scanner, writer  # noqa: E402
from truthgen.gantry import AXIS_EFFECTS, GantryTruth  # noqa: E402
from truthgen.scenes import SCENES  # noqa: E402


def _streams(seed):
    """Independent random streams per concern, so that adding an effect to a case does not
    reshuffle the noise of the others."""
    return [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(4)]


def _axis_effect(case):
    found = [e for e in case.effects if e["name"] in AXIS_EFFECTS]
    if len(found) > 1:
        raise ValueError(f"{case.name}: at most one axis effect per case")
    return found[0] if found else None


def gantry_truth(case):
    rng_gantry = _streams(case.seed)[0]
    return GantryTruth(case.trajectory, case.duration_s, _axis_effect(case), rng_gantry)


def generate(case, out_dir, answers_only=False):
    _, rng_foliage, rng_smoke, rng_noise = _streams(case.seed)
    gantry = gantry_truth(case)
    scene = case.scene_def if case.scene_def is not None else SCENES[case.scene]
    n_beams = int(round(case.fov_deg / case.res_deg)) + 1
    if answers_only:
        latency = next((e["latency_s"] for e in case.effects if e["name"] == "pose_latency"), 0.0)
        stamps = scanner.scan_times(case, latency) + latency
    else:
        stamps, counts = scanner.simulate(case, scene, gantry, rng_foliage, rng_smoke, rng_noise)
        writer.write_recording(os.path.join(out_dir, case.name), case, scene, gantry, stamps,
                               counts)
    answer = answers.build(case, stamps, gantry, n_beams)
    writer.write_answer(os.path.join(out_dir, "answers", case.name + ".json"), answer)
    return answer


def describe(effects, hidden=()):
    if not effects and not hidden:
        return "(nothing)"
    parts = []
    for e in list(effects) + [dict(h, name="outside:" + h["name"]) for h in hidden]:
        params = ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in e.items() if k != "name")
        parts.append(f"{e['name']}({params})")
    return " + ".join(parts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", help="directory to write the recordings and answers/ into")
    parser.add_argument("--case", action="append", default=[], help="a case name (repeatable)")
    parser.add_argument("--all", action="store_true", help="every case of the catalogue")
    parser.add_argument("--list", action="store_true", help="list the catalogue and exit")
    parser.add_argument("--answers-only", action="store_true",
                        help="write only the answers (fast; for checker tests)")
    parser.add_argument("--set", choices=("tuning", "held-out"), default="tuning",
                        help="the tuning catalogue (default) or the held-out set")
    parser.add_argument("--seed", type=int, default=held_out.MASTER_SEED,
                        help="the held-out set's master seed")
    args = parser.parse_args()
    cases = catalogue.build() if args.set == "tuning" else held_out.build(args.seed)
    by_name = {c.name: c for c in cases}
    if args.list:
        for c in cases:
            print(f"{c.name:24s} {c.scene:8s} {c.duration_s:5.1f} s {c.scan_rate_hz:5.1f} Hz  "
                  f"{describe(c.effects, c.outside)}")
        return 0
    if not args.out or not (args.all or args.case):
        parser.error("give --out DIR and --all or --case NAME (or --list)")
    unknown = [n for n in args.case if n not in by_name]
    if unknown:
        parser.error(f"unknown case(s) {', '.join(unknown)}; --list shows the catalogue")
    selected = cases if args.all else [by_name[n] for n in args.case]
    for case in selected:
        start = time.time()
        generate(case, args.out, args.answers_only)
        print(f"{case.name:24s} {time.time() - start:5.2f} s  "
              f"{describe(case.effects, case.outside)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
