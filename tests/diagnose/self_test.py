#!/usr/bin/env python3
"""Self-test of check_diagnosis.py (sistr diagnose does not run here): hand-written answers and
diagnoses that must pass or fail for a stated reason, then every answer of the catalogue
against a diagnosis that states its truth (must pass) and one with each parameter moved past
its tolerance, its effect left out, an extra effect, or its region moved (each must fail);
the same over the held-out set's answers, whose physics outside the table must be covered by an
unexplained region or empirical effect on an expected variable (another variable, or nothing
covering it, must fail); and run_all.py end to end (both sets, the known-failures rules) with a
stand-in for sistr that is truthful on some cases only.

Usage: self_test.py WORK_DIR   (exit 0 when every expectation holds)
"""
import copy
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_diagnosis  # noqa: E402

NULL_ANSWER = {
    "format": "sistr-truth-answer/1", "case": "hand-null", "recording": "hand-null",
    "mismatch": False, "effects": [], "allowed_extra_effects": [],
}

SMOKE_ANSWER = {
    "format": "sistr-truth-answer/1", "case": "hand-smoke", "recording": "hand-smoke",
    "mismatch": True, "allowed_extra_effects": [],
    "effects": [
        {"name": "obscurant",
         "params": {"visibility_m": 9.0, "t0": 5.0, "t1": 20.0, "beam0": 30, "beam1": 330},
         "tolerance": {"visibility_m": {"ratio": 2.0}, "t0": {"abs": 0.75}, "t1": {"abs": 0.75},
                       "beam0": {"abs": 6}, "beam1": {"abs": 6}},
         "region": {"channel": "scans", "t0": 5.0, "t1": 20.0, "beam0": 30, "beam1": 330,
                    "axis": None},
         "region_required": True},
        {"name": "downwash_clearing", "params": {"half_angle_deg": 25.0},
         "tolerance": {"half_angle_deg": {"abs": 3.0}},
         "region": {"channel": "scans", "t0": 5.0, "t1": 20.0, "beam0": 130, "beam1": 230,
                    "axis": None},
         "region_required": False},
    ],
}

STICTION_ANSWER = {
    "format": "sistr-truth-answer/1", "case": "hand-stiction", "recording": "hand-stiction",
    "mismatch": True, "allowed_extra_effects": [],
    "effects": [
        {"name": "stiction", "params": {"axis": "z", "v_min": 0.09},
         "tolerance": {"axis": {"equals": "z"}, "v_min": {"interval": [0.07, 0.11]}},
         "region": {"channel": "gantry", "t0": 4.0, "t1": 27.0, "beam0": None, "beam1": None,
                    "axis": "z"},
         "region_required": True},
    ],
}


OUTSIDE_ANSWER = {
    "format": "sistr-truth-answer/1", "case": "hand-outside", "recording": "hand-outside",
    "mismatch": True, "allowed_extra_effects": [], "effects": [],
    "outside": [{"name": "beam_periodic", "params": {"amplitude_m": 0.02, "period_beams": 40.0,
                                                     "phase_rad": 0.3},
                 "expected_variables": ["beam"],
                 "region": {"channel": "scans", "t0": 0.01, "t1": 30.0, "beam0": None,
                            "beam1": None, "axis": None}}],
}


def diagnosis(effects=(), regions=(), mismatch=True, unexplained=()):
    return {"format": "sistr-diagnosis/1", "mismatch": mismatch,
            "baseline": {"scans": {"n": 1000, "rms_m": 0.5, "nll_per_sample": 9.0}},
            "regions": list(regions), "effects": list(effects),
            "unexplained": list(unexplained)}


def unexplained(variable, t0=0.5, t1=29.0, **extra):
    """An unexplained entry of spec 6.1 whose strongest correlate is `variable`."""
    entry = {"channel": "scans", "t0": t0, "t1": t1, "beam0": 0, "beam1": 360, "axis": None,
             "what": "residual with structure",
             "correlates": [{"variable": variable, "explained_fraction": 0.45},
                            {"variable": "range_m", "explained_fraction": 0.02}]}
    entry.update(extra)
    return entry


EMPIRICAL_BEAM = {"name": "empirical", "region": 0,
                  "params": {"variable": "beam", "form": "Fourier series in beam, 8 terms"}}
WHOLE_SCANS = [{"channel": "scans", "t0": 0.5, "t1": 29.0, "beam0": 0, "beam1": 360,
                "axis": None, "what": "periodic across the beams"}]


SMOKE_REGIONS = [{"channel": "scans", "t0": 5.2, "t1": 19.8, "beam0": 33, "beam1": 328,
                  "axis": None, "what": "short returns near 1 m"}]
SMOKE_GOOD = [
    {"name": "obscurant", "region": 0, "params": {"visibility_m": 12.5, "t0": 5.3, "t1": 19.6,
                                                  "beam0": 34, "beam1": 327}},
    {"name": "downwash_clearing", "region": None, "params": {"half_angle_deg": 23.5}},
]
STICTION_REGIONS = [{"channel": "gantry", "t0": 3.9, "t1": 27.0, "beam0": None, "beam1": None,
                     "axis": "z", "what": "z encoder stays put under slow commands"}]
STICTION_GOOD = [{"name": "stiction", "region": 0, "params": {"axis": "z", "v_min": 0.1}}]


def _with(effects, index, **params):
    changed = copy.deepcopy(list(effects))
    changed[index]["params"].update(params)
    return changed


HAND_CASES = [
    # (what, answer, diagnosis, expected to pass)
    ("null answered mismatch false passes", NULL_ANSWER, diagnosis(mismatch=False), True),
    ("null answered with an effect fails", NULL_ANSWER,
     diagnosis([{"name": "range_bias", "params": {"bias_m": 0.004}, "region": None}]), False),
    ("null answered mismatch true without effects fails", NULL_ANSWER, diagnosis(), False),
    ("smoke with clearing found passes", SMOKE_ANSWER, diagnosis(SMOKE_GOOD, SMOKE_REGIONS), True),
    ("visibility 4 m for 9 m (beyond factor 2) fails", SMOKE_ANSWER,
     diagnosis(_with(SMOKE_GOOD, 0, visibility_m=4.0), SMOKE_REGIONS), False),
    ("smoke start 1.5 s late fails", SMOKE_ANSWER,
     diagnosis(_with(SMOKE_GOOD, 0, t0=6.5), SMOKE_REGIONS), False),
    ("clearing left out fails", SMOKE_ANSWER, diagnosis(SMOKE_GOOD[:1], SMOKE_REGIONS), False),
    ("smoke without a region fails (required)", SMOKE_ANSWER,
     diagnosis([dict(SMOKE_GOOD[0], region=None), SMOKE_GOOD[1]], SMOKE_REGIONS), False),
    ("smoke region on other beams fails", SMOKE_ANSWER,
     diagnosis(SMOKE_GOOD, [dict(SMOKE_REGIONS[0], beam0=340, beam1=360)]), False),
    ("extra range_bias beside the smoke fails", SMOKE_ANSWER,
     diagnosis(SMOKE_GOOD + [{"name": "range_bias", "params": {"bias_m": 0.01}, "region": None}],
               SMOKE_REGIONS), False),
    ("the extra passes when the answer allows it",
     dict(SMOKE_ANSWER, allowed_extra_effects=["range_bias"]),
     diagnosis(SMOKE_GOOD + [{"name": "range_bias", "params": {"bias_m": 0.01}, "region": None}],
               SMOKE_REGIONS), True),
    ("stiction on z within the speed interval passes", STICTION_ANSWER,
     diagnosis(STICTION_GOOD, STICTION_REGIONS), True),
    ("stiction on the wrong axis fails", STICTION_ANSWER,
     diagnosis(_with(STICTION_GOOD, 0, axis="x"), [dict(STICTION_REGIONS[0], axis="x")]), False),
    ("stiction v_min above the slowest moving speed fails", STICTION_ANSWER,
     diagnosis(_with(STICTION_GOOD, 0, v_min=0.13), STICTION_REGIONS), False),
    ("stiction region in the scans channel fails", STICTION_ANSWER,
     diagnosis(STICTION_GOOD, [dict(STICTION_REGIONS[0], channel="scans")]), False),
    ("a parameter that is not a number fails", STICTION_ANSWER,
     diagnosis(_with(STICTION_GOOD, 0, v_min="slow"), STICTION_REGIONS), False),
    ("a region index out of range fails", STICTION_ANSWER,
     diagnosis([dict(STICTION_GOOD[0], region=3)], STICTION_REGIONS), False),
    ("the wrong format fails", STICTION_ANSWER,
     dict(diagnosis(STICTION_GOOD, STICTION_REGIONS), format="sistr-diagnosis/0"), False),
    # Physics outside the table (spec 6.1): no named effect, covered, the expected variable.
    ("outside: an unexplained region whose strongest correlate is beam passes", OUTSIDE_ANSWER,
     diagnosis(unexplained=[unexplained("beam")]), True),
    ("outside: an empirical effect on beam passes", OUTSIDE_ANSWER,
     diagnosis([EMPIRICAL_BEAM], WHOLE_SCANS), True),
    ("outside: noise_level named for it fails, though the region is right", OUTSIDE_ANSWER,
     diagnosis([{"name": "noise_level", "params": {"sd_m": 0.016}, "region": None}],
               unexplained=[unexplained("beam")]), False),
    ("outside: the strongest correlate range_m (beam second) fails", OUTSIDE_ANSWER,
     diagnosis(unexplained=[unexplained("range_m", correlates=[
         {"variable": "range_m", "explained_fraction": 0.3},
         {"variable": "beam", "explained_fraction": 0.2}])]), False),
    ("outside: an empirical effect on time_s fails", OUTSIDE_ANSWER,
     diagnosis([dict(EMPIRICAL_BEAM, params={"variable": "time_s", "form": "spline"})],
               WHOLE_SCANS), False),
    ("outside: mismatch false fails", OUTSIDE_ANSWER, diagnosis(mismatch=False), False),
    ("outside: a mismatch nothing covers fails", OUTSIDE_ANSWER, diagnosis(), False),
    ("outside: an unexplained region after its span fails", OUTSIDE_ANSWER,
     diagnosis(unexplained=[unexplained("beam", t0=40.0, t1=50.0)]), False),
    ("outside: correlations without spec 6.1's correlates list fail the variable", OUTSIDE_ANSWER,
     diagnosis(unexplained=[dict(unexplained("beam"), correlates=None,
                                 correlations={"beam": 0.4})]), False),
    ("an empirical effect beside a named one, with nothing outside the table, fails",
     STICTION_ANSWER, diagnosis(STICTION_GOOD + [dict(EMPIRICAL_BEAM, region=None)],
                                STICTION_REGIONS), False),
]


def truthful(answer):
    """A diagnosis stating the answer's own truth, with the expected regions; physics outside
    the table as unexplained regions whose strongest correlate is the expected variable."""
    regions, effects = [], []
    for hidden in answer["effects"]:
        regions.append(dict(hidden["region"], what="expected"))
        effects.append({"name": hidden["name"], "params": dict(hidden["params"]),
                        "region": len(regions) - 1})
    found = [unexplained(o["expected_variables"][0], o["region"]["t0"], o["region"]["t1"])
             for o in answer.get("outside", [])]
    return diagnosis(effects, regions, mismatch=answer["mismatch"], unexplained=found)


def past_tolerance(tolerance, truth):
    """A value just outside the tolerance."""
    if "equals" in tolerance:
        return {"x": "y", "y": "z", "z": "x"}.get(truth, "x")
    if "abs" in tolerance:
        return truth + 1.5 * tolerance["abs"]
    if "rel" in tolerance:
        return truth * (1.0 + 1.5 * tolerance["rel"])
    if "ratio" in tolerance:
        return truth * tolerance["ratio"] * 1.2
    if "interval" in tolerance:
        return tolerance["interval"][1] * 1.2
    raise ValueError(tolerance)


def catalogue_variants(answer):
    """(what, diagnosis, expected to pass) built from one generated answer."""
    good = truthful(answer)
    yield "states the truth", good, True
    if not answer["mismatch"]:
        yield "claims a bias", diagnosis([{"name": "range_bias", "params": {"bias_m": 0.03},
                                           "region": None}]), False
        return
    for i, hidden in enumerate(answer["effects"]):
        for param, tolerance in hidden["tolerance"].items():
            bad = copy.deepcopy(good)
            bad["effects"][i]["params"][param] = past_tolerance(tolerance,
                                                                hidden["params"][param])
            yield f"{hidden['name']}.{param} past tolerance", bad, False
        bad = copy.deepcopy(good)
        del bad["effects"][i]
        for e in bad["effects"]:
            e["region"] = None if e["region"] is None else bad["regions"].index(
                good["regions"][e["region"]])
        yield f"{hidden['name']} left out", bad, False
        bad = copy.deepcopy(good)
        region = bad["regions"][i]
        region["t0"], region["t1"] = region["t1"] + 5.0, region["t1"] + 9.0
        if hidden["region_required"]:
            yield f"{hidden['name']} region after the expected span", bad, False
    for k, hidden in enumerate(answer.get("outside", [])):
        bad = copy.deepcopy(good)
        bad["unexplained"][k]["correlates"][0]["variable"] = next(
            v for v in ("range_m", "speed_mps", "roll") if v not in hidden["expected_variables"])
        yield f"outside {hidden['name']} pointed at another variable", bad, False
        bad = copy.deepcopy(good)
        del bad["unexplained"][k]
        yield f"outside {hidden['name']} not covered", bad, False
        bad = copy.deepcopy(good)
        bad["unexplained"][k]["correlates"] = None
        bad["effects"].append({"name": "empirical", "region": None,
                               "params": {"variable": hidden["expected_variables"][0],
                                          "form": "binned means"}})
        yield f"outside {hidden['name']} as an empirical effect", bad, True
    extra = "noise_level" if all(e["name"] != "noise_level" for e in answer["effects"]) \
        else "range_bias"
    bad = copy.deepcopy(good)
    bad["effects"].append({"name": extra, "params": {}, "region": None})
    yield f"extra {extra}", bad, False


def run_cli(work, answer, diag):
    """The command-line form, to check its exit status too."""
    a, d = os.path.join(work, "answer.json"), os.path.join(work, "diagnosis.json")
    json.dump(answer, open(a, "w"))
    json.dump(diag, open(d, "w"))
    result = subprocess.run([sys.executable, os.path.join(HERE, "check_diagnosis.py"), a, d],
                            capture_output=True, text=True)
    return result.returncode == 0, result.stdout


FAKE_SISTR = """#!{python}
# A stand-in for `sistr diagnose` that reads the answer it should not know: truthful for
# {truthful}, wrong (no effects) otherwise. It only exercises run_all.py's plumbing.
import json, os, sys
sys.path.insert(0, {here!r})
import self_test
recording, out = sys.argv[2], sys.argv[4]
name = os.path.basename(recording.rstrip("/"))
answer = json.load(open(os.path.join(os.path.dirname(recording), "answers", name + ".json")))
diag = self_test.truthful(answer) if name in {truthful!r} else self_test.diagnosis(mismatch=False)
json.dump(diag, open(out, "w"))
"""


def check_run_all(work):
    """run_all.py against a stand-in sistr: the truthful cases pass, the wrong one fails the run."""
    truthful_cases = ["c01-urban-xsweep", "c10-urban-xsweep"]
    fake = os.path.join(work, "fake-sistr")
    with open(fake, "w") as f:
        f.write(FAKE_SISTR.format(python=sys.executable, here=HERE, truthful=truthful_cases))
    os.chmod(fake, 0o755)
    cases = truthful_cases + ["c23-urban-xsweep"]
    result = subprocess.run([sys.executable, os.path.join(HERE, "run_all.py"), "--sistr", fake,
                             "--work", os.path.join(work, "run_all"), "--quiet"]
                            + sum((["--case", c] for c in cases), []),
                            capture_output=True, text=True)
    lines = {line.split()[0]: line.split()[-1] for line in result.stdout.splitlines() if line}
    good = (result.returncode == 1 and lines.get("c01-urban-xsweep") == "pass"
            and lines.get("c10-urban-xsweep") == "pass" and lines.get("c23-urban-xsweep") == "FAIL")
    print(f"{'ok  ' if good else 'FAIL'} run_all.py: two truthful cases pass, a wrong one fails "
          f"the run (exit {result.returncode})")
    if not good:
        print(result.stdout, result.stderr)
    return good


def check_variants(work, which):
    """(variants checked, failures) over every answer of one set."""
    subprocess.run([sys.executable, os.path.join(HERE, "truth_generator.py"), "--out",
                    os.path.join(work, which), "--set", which, "--all", "--answers-only"],
                   check=True, capture_output=True)
    answers_dir = os.path.join(work, which, "answers")
    checked = failures = 0
    for name in sorted(os.listdir(answers_dir)):
        answer = json.load(open(os.path.join(answers_dir, name)))
        for what, diag, expect in catalogue_variants(answer):
            passed, rows = check_diagnosis.check(answer, diag)
            checked += 1
            if passed != expect:
                failures += 1
                print(f"FAIL {answer['case']}: a diagnosis that {what} "
                      f"{'passed' if passed else 'failed'}")
                check_diagnosis.print_table(answer["case"], rows, passed)
    return checked, failures


def check_run_all_held_out(work):
    """run_all.py --set held-out with a known-failures file: a listed failure is reported and
    does not fail the run, a listed case that passes is reported, an unlisted failure fails."""
    sys.path.insert(0, HERE)
    from truthgen import held_out
    cases = held_out.build()
    outside_case = next(c.name for c in cases if c.outside and not c.effects)
    null_case = next(c.name for c in cases if not c.outside and not c.effects)
    wrong_case = next(c.name for c in cases if c.effects)
    fake = os.path.join(work, "fake-sistr-held-out")
    with open(fake, "w") as f:
        f.write(FAKE_SISTR.format(python=sys.executable, here=HERE,
                                  truthful=[outside_case, null_case]))
    os.chmod(fake, 0o755)
    known = os.path.join(work, "held_out_known.txt")

    def run(listed):
        with open(known, "w") as f:
            f.write("# a comment\n" + "".join(f"{n}  # reason\n" for n in listed))
        return subprocess.run([sys.executable, os.path.join(HERE, "run_all.py"), "--sistr", fake,
                               "--work", os.path.join(work, "run_all_held_out"), "--quiet",
                               "--set", "held-out", "--known-failures", known]
                              + sum((["--case", c] for c in (outside_case, null_case,
                                                             wrong_case)), []),
                              capture_output=True, text=True)

    listed = run([wrong_case, null_case])
    unlisted = run([])
    good = (listed.returncode == 0 and f"known failure {null_case} now passes" in listed.stdout
            and "held-out: 2/3 cases pass" in listed.stdout
            and f"FAIL {wrong_case} (known)" in listed.stdout
            and unlisted.returncode == 1 and "unexpected failures: " + wrong_case in unlisted.stdout)
    print(f"{'ok  ' if good else 'FAIL'} run_all.py --set held-out: a listed failure does not fail "
          f"the run (exit {listed.returncode}), a listed pass is reported, an unlisted failure "
          f"fails it (exit {unlisted.returncode})")
    if not good:
        print(listed.stdout, listed.stderr, unlisted.stdout, unlisted.stderr)
    return good


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    work = sys.argv[1]
    os.makedirs(work, exist_ok=True)
    failures = 0
    for what, answer, diag, expect in HAND_CASES:
        passed, text = run_cli(work, answer, diag)
        good = passed == expect
        failures += not good
        print(f"{'ok  ' if good else 'FAIL'} {what}")
        if not good:
            print(text)
    n_checked = 0
    for which in ("tuning", "held-out"):
        checked, failed = check_variants(work, which)
        n_checked += checked
        failures += failed
    failures += not check_run_all(work)
    failures += not check_run_all_held_out(work)
    print(f"{len(HAND_CASES)} hand-written cases, {n_checked} catalogue variants, run_all.py: "
          f"{failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
