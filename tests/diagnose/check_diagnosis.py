#!/usr/bin/env python3
"""Compares a `sistr diagnose` result (recording-format.md section 6) with a truth answer.

A null answer (nothing hidden) needs mismatch false and no effects. Otherwise every hidden
effect must be named, each of its parameters within the answer's tolerance, and the region the
effect points to must overlap the expected one (channel, time span, beams, axis): required for
localised effects (obscurant, the axis effects), checked when given for the others. Effects
beyond the hidden ones fail unless the answer lists them in allowed_extra_effects.
Physics outside the table (an answer's `outside`, the held-out set): mismatch true, none of the
twelve names for it (strict: a named effect it does not hide fails), an `empirical` effect or an
`unexplained` region over its span (spec 6.1), and the variable that evidence points to (the
empirical effect's `variable`, the unexplained region's strongest correlate) one of the
answer's expected_variables. `empirical` effects are extras anywhere else.

Usage: check_diagnosis.py ANSWER.json DIAGNOSIS.json   (prints a table; exit 1 on any failure)
"""
import json
import math
import sys

TIME_SLACK_S = 0.25   # a region touching the expected span within a quarter second overlaps


def within(tolerance, truth, found):
    """(ok, text) for one parameter."""
    if "equals" in tolerance:
        return str(found).lower() == str(tolerance["equals"]).lower(), "=="
    if not isinstance(found, (int, float)) or isinstance(found, bool) or not math.isfinite(found):
        return False, "not a number"
    if "abs" in tolerance:
        return abs(found - truth) <= tolerance["abs"], f"+-{tolerance['abs']:.4g}"
    if "rel" in tolerance:
        return (abs(found - truth) <= tolerance["rel"] * abs(truth),
                f"+-{100 * tolerance['rel']:.0f}%")
    if "ratio" in tolerance:
        k = tolerance["ratio"]
        return truth / k <= found <= truth * k, f"x/{k:g}"
    if "interval" in tolerance:
        lo, hi = tolerance["interval"]
        return lo <= found <= hi, f"[{lo:g}, {hi:g}]"
    raise ValueError(f"unknown tolerance {tolerance}")


def overlaps(expected, region):
    """(ok, reason) whether a diagnosis region overlaps the expected one."""
    if region.get("channel") != expected["channel"]:
        return False, f"channel {region.get('channel')!r}, expected {expected['channel']!r}"
    t0, t1 = region.get("t0"), region.get("t1")
    if t0 is None or t1 is None:
        return False, "region without t0/t1"
    if max(t0, expected["t0"]) > min(t1, expected["t1"]) + TIME_SLACK_S:
        return False, f"time {t0:g}-{t1:g} s, expected {expected['t0']:g}-{expected['t1']:g} s"
    if expected.get("beam0") is not None and region.get("beam0") is not None:
        b0, b1 = region["beam0"], region.get("beam1", region["beam0"])
        if max(b0, expected["beam0"]) > min(b1, expected["beam1"]):
            return False, f"beams {b0}-{b1}, expected {expected['beam0']}-{expected['beam1']}"
    if expected.get("axis") is not None and region.get("axis") != expected["axis"]:
        return False, f"axis {region.get('axis')!r}, expected {expected['axis']!r}"
    return True, "overlaps"


def _pick(candidates, hidden):
    """The diagnosis effect that answers a hidden one: same name, and same axis if it has one."""
    axis = hidden["params"].get("axis")
    same_axis = [e for e in candidates if e.get("params", {}).get("axis") == axis]
    return (same_axis or candidates or [None])[0]


def check(answer, diagnosis):
    """Returns (ok, rows); each row is (effect, item, expected, found, rule, verdict)."""
    rows = []

    def row(effect, item, expected, found, rule, ok):
        rows.append((effect, item, expected, found, rule, "ok" if ok else "FAIL"))
        return ok

    ok = row("-", "format", "sistr-diagnosis/1", diagnosis.get("format"), "==",
             diagnosis.get("format") == "sistr-diagnosis/1")
    ok &= row("-", "mismatch", answer["mismatch"], diagnosis.get("mismatch"), "==",
              diagnosis.get("mismatch") is answer["mismatch"])
    effects = list(diagnosis.get("effects") or [])
    regions = diagnosis.get("regions") or []
    used = set()
    for hidden in answer["effects"]:
        name = hidden["name"]
        candidates = [e for i, e in enumerate(effects) if e.get("name") == name and i not in used]
        found = _pick(candidates, hidden)
        if found is None:
            ok &= row(name, "named", "yes", "no", "", False)
            continue
        used.add(next(i for i, e in enumerate(effects) if e is found))
        row(name, "named", "yes", "yes", "", True)
        params = found.get("params") or {}
        for param, tolerance in hidden["tolerance"].items():
            truth = hidden["params"][param]
            value = params.get(param)
            good, rule = within(tolerance, truth, value) if value is not None else (False, "absent")
            ok &= row(name, param, _fmt(truth), _fmt(value), rule, good)
        index = found.get("region")
        if index is None:
            ok &= row(name, "region", "required" if hidden["region_required"] else "optional",
                      "none", "", not hidden["region_required"])
        elif not isinstance(index, int) or not 0 <= index < len(regions):
            ok &= row(name, "region", "an index into regions", _fmt(index), "", False)
        else:
            good, reason = overlaps(hidden["region"], regions[index])
            ok &= row(name, "region", _region_text(hidden["region"]),
                      _region_text(regions[index]), reason, good)
    for hidden in answer.get("outside", []):
        ok &= _check_outside(hidden, effects, regions, diagnosis.get("unexplained") or [], used,
                             row)
    allowed = set(answer.get("allowed_extra_effects", []))
    for i, extra in enumerate(effects):
        if i not in used:
            ok &= row(extra.get("name"), "extra", "allowed" if extra.get("name") in allowed
                      else "not hidden", "named", "", extra.get("name") in allowed)
    if diagnosis.get("unexplained") and not answer.get("outside"):
        rows.append(("-", "unexplained", "[]", f"{len(diagnosis['unexplained'])} region(s)",
                     "warning", "warn"))
    return bool(ok), rows


def _strongest(entry):
    """The first variable of an unexplained entry's correlates (spec 6.1: strongest first)."""
    correlates = entry.get("correlates")
    if isinstance(correlates, list) and correlates and isinstance(correlates[0], dict):
        return correlates[0].get("variable")
    return None


def _check_outside(hidden, effects, regions, unexplained, used, row):
    """Physics outside the table: covered by empirical effects or unexplained regions over its
    span, pointing at one of the expected variables. Marks the empirical effects as used."""
    name = "outside:" + hidden["name"]
    empirical = [i for i, e in enumerate(effects) if e.get("name") == "empirical"]
    used.update(empirical)
    covering = [u for u in unexplained if overlaps(hidden["region"], u)[0]]
    ok = row(name, "covered", "empirical or unexplained",
             f"{len(empirical)} empirical, {len(covering)} unexplained over its span", "",
             bool(empirical or covering))
    pointed = [(effects[i].get("params") or {}).get("variable") for i in empirical]
    pointed += [_strongest(u) for u in covering]
    expected = hidden["expected_variables"]
    ok &= row(name, "variable", "/".join(expected),
              ",".join(sorted({"no correlates" if v is None else str(v) for v in pointed}))
              or "none", "strongest",
              any(v in expected for v in pointed))
    return ok


def _fmt(value):
    if isinstance(value, float):
        return f"{value:.5g}"
    return str(value)


def _region_text(r):
    text = f"{r.get('channel')} {_fmt(r.get('t0'))}-{_fmt(r.get('t1'))} s"
    if r.get("beam0") is not None:
        text += f" beams {r.get('beam0')}-{r.get('beam1')}"
    if r.get("axis") is not None:
        text += f" axis {r.get('axis')}"
    return text


def print_table(case, rows, ok):
    widths = [max(len(str(r[k])) for r in rows + [("effect", "item", "expected", "found",
                                                       "rule", "verdict")]) for k in range(6)]
    print(f"== {case}: {'PASS' if ok else 'FAIL'}")
    for r in [("effect", "item", "expected", "found", "rule", "verdict")] + rows:
        print("  " + "  ".join(str(v).ljust(w) for v, w in zip(r, widths)).rstrip())


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    answer = json.load(open(sys.argv[1]))
    try:
        diagnosis = json.load(open(sys.argv[2]))
    except (OSError, json.JSONDecodeError) as e:
        print(f"{sys.argv[2]}: not a readable diagnosis: {e}")
        return 1
    ok, rows = check(answer, diagnosis)
    print_table(answer["case"], rows, ok)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
