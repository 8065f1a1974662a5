"""The answer of a case: what it hides, the tolerance on each parameter and why, and where.

A tolerance is one of {"abs": d} (|found - true| <= d), {"rel": f} (<= f * |true|),
{"ratio": k} (true / k <= found <= true * k), {"interval": [lo, hi]} (lo <= found <= hi) or
{"equals": v}. They are set by what a recording can tell apart under the nominal model's own
uncertainty (range noise, rounding, encoder noise, the floor as an infinite plane) and by what
the spec leaves to a model (the physics of smoke and footprints), never by a diagnoser.
"""
import math

from . import outside

FORMAT = "sistr-truth-answer/1"

_DEG = math.pi / 180.0

# (tolerance, why) per effect and parameter; "interval" for stiction is filled per case.
TOLERANCES = {
    "obscurant": {
        "visibility_m": ({"ratio": 2.0}, "the spec fixes no smoke model: Koschmieder 2 % vs 5 % "
                         "alone differ by 1.31, and the backscatter model (overlap peak, patchy "
                         "density) is the generator's own; a factor 2 still separates 5 from 20 m"),
        "t0": ({"abs": 0.75}, "edges are sharp in time; 0.75 s is 3 scans at 5 Hz and allows "
               "for patchy smoke whose first scans may see through"),
        "t1": ({"abs": 0.75}, "as t0"),
        "beam0": ({"abs": 6}, "3 deg: at the span's edge each beam is blinded with probability "
                  "0.4-1 per scan, so the first blinded beam is found within a few beams"),
        "beam1": ({"abs": 6}, "as beam0"),
    },
    "downwash_clearing": {
        "half_angle_deg": ({"abs": 3.0}, "6 beams; the clear sector's edge is as sharp as the "
                           "obscurant's beam edge"),
    },
    "range_bias": {
        "bias_m": ({"abs": 0.006}, "statistical error is < 0.1 mm; what remains is the nominal "
                   "model's own slack: rounding (+-0.5 mm), encoder noise moving oblique hits, and "
                   "a fit that trades a little bias for scale; 6 mm is under a third of 2 cm"),
    },
    "range_scale": {
        "scale": ({"abs": 0.0025}, "0.25 % is 5-8 mm over the 2-3 m ranges that dominate, the "
                  "same slack as range_bias; under a third of the smallest scale hidden (0.8 %)"),
    },
    "warmup_drift": {
        "amplitude_m": ({"abs": 0.012}, "the drift is seen only over the first few time "
                        "constants and trades against a constant bias"),
        "time_constant_s": ({"rel": 0.35}, "an exponential's time constant from a decay of 3-5 "
                            "cm in 1.1 cm noise is known to about a third"),
    },
    "noise_level": {
        "sd_m": ({"rel": 0.15}, "sd is estimated from 1e5-1e6 residuals; encoder noise adds a few "
                 "mm in quadrature on oblique beams and rounding 0.3 mm"),
    },
    "mount_misalignment": {
        "roll": ({"abs": 0.5 * _DEG}, "out of the scan plane, seen only where the scan line "
                 "crosses depth edges: 0.5 deg is 1.7 cm at 2 m, a beam spacing"),
        "pitch": ({"abs": 0.5 * _DEG}, "as roll"),
        "yaw": ({"abs": 0.25 * _DEG}, "in the scan plane, it shifts every beam's angle and so "
                "every range on the floor and walls: known better than the out-of-plane angles"),
    },
    "pose_latency": {
        "latency_s": ({"abs": 0.015}, "at 0.3-0.5 m/s or 0.35 rad/s, 15 ms is 5-7 mm of motion, "
                      "under the range noise; less than half the smallest latency hidden"),
    },
    "mixed_pixels": {
        "beam_divergence_rad": ({"ratio": 1.6}, "the footprint's energy profile (uniform here, "
                                "Gaussian for others) and the edge rule are model choices; the "
                                "mixing zone's width is what the data fix"),
    },
    "servo_lag": {
        "axis": ({"equals": None}, "the axis is named in the answer"),
        "time_constant_s": ({"rel": 0.25}, "the lag is v * tau during moves at 0.3-0.4 m/s, 4-16 "
                            "cm against 1 mm encoder noise; 25 % allows a model with one more "
                            "rig-sample delay (10 ms) and a different discretisation"),
    },
    "velocity_limit": {
        "axis": ({"equals": None}, "the axis is named in the answer"),
        "v_max": ({"rel": 0.10}, "the saturated speed is read directly off the encoders over "
                  "seconds of motion"),
    },
    "stiction": {
        "axis": ({"equals": None}, "the axis is named in the answer"),
        "v_min": ({"interval": None}, "the recording only shows which commanded speeds moved the "
                  "axis: any v_min between the fastest stalled and the slowest moving speed "
                  "explains it equally"),
    },
}

SCAN_WIDE = ("range_bias", "range_scale", "noise_level", "mount_misalignment", "pose_latency",
             "mixed_pixels")


def _tolerance(effect, case):
    tol, why = {}, {}
    for param, (t, reason) in TOLERANCES[effect["name"]].items():
        t = dict(t)
        if "equals" in t:
            t["equals"] = effect[param]
        if "interval" in t:
            speeds = [v for v in case.trajectory.segment_speeds(effect["axis"]) if v > 1e-9]
            stalled = [v for v in speeds if v < effect["v_min"]]
            moving = [v for v in speeds if v >= effect["v_min"]]
            if not stalled or not moving:
                raise ValueError(f"{case.name}: stiction needs commanded speeds on both sides")
            t["interval"] = [round(max(stalled), 6), round(min(moving), 6)]
        tol[param], why[param] = t, reason
    return tol, why


def _region(effect, case, scans_t, gantry, effects_by_name, n_beams):
    name = effect["name"]
    whole = {"channel": "scans", "t0": round(float(scans_t[0]), 6),
             "t1": round(float(scans_t[-1]), 6), "beam0": 0, "beam1": n_beams - 1, "axis": None}
    if name == "obscurant":
        return {"channel": "scans", "t0": effect["t0"], "t1": effect["t1"],
                "beam0": effect["beam0"], "beam1": effect["beam1"], "axis": None}, True
    if name == "downwash_clearing":
        smoke = effects_by_name["obscurant"]
        half_beams = int(round(effect["half_angle_deg"] / case.res_deg))
        middle = (n_beams - 1) // 2
        return {"channel": "scans", "t0": smoke["t0"], "t1": smoke["t1"],
                "beam0": middle - half_beams, "beam1": middle + half_beams, "axis": None}, False
    if name == "warmup_drift":
        region = dict(whole)
        region["t1"] = round(min(float(scans_t[-1]), 3.0 * effect["time_constant_s"]), 6)
        return region, False
    if name in SCAN_WIDE:
        return whole, False
    if name in ("servo_lag", "velocity_limit", "stiction"):
        t0, t1 = gantry.affected_span()
        return {"channel": "gantry", "t0": round(t0, 3), "t1": round(t1, 3), "beam0": None,
                "beam1": None, "axis": effect["axis"]}, True
    raise ValueError(f"unknown effect {name}")


def _outside_entry(hidden, scans_t):
    """What a diagnosis must say of physics outside the table: a mismatch, none of the twelve
    names for it, and an unexplained region or empirical effect over its span (spec 6.1),
    whose strongest variable is one of expected_variables."""
    t0 = float(scans_t[0])
    if hidden["name"] == "thermal_step":
        t0 = max(t0, hidden["t_step_s"] - 0.5)
    return {"name": hidden["name"], "params": {k: v for k, v in hidden.items() if k != "name"},
            "expected_variables": list(outside.EXPECTED_VARIABLES[hidden["name"]]),
            "why": outside.WHY[hidden["name"]],
            "region": {"channel": "scans", "t0": round(t0, 6), "t1": round(float(scans_t[-1]), 6),
                       "beam0": None, "beam1": None, "axis": None}}


def build(case, scans_t, gantry, n_beams):
    by_name = {e["name"]: e for e in case.effects}
    entries = []
    for effect in case.effects:
        tol, why = _tolerance(effect, case)
        region, required = _region(effect, case, scans_t, gantry, by_name, n_beams)
        params = {k: v for k, v in effect.items() if k != "name"}
        entries.append({"name": effect["name"], "params": params, "tolerance": tol, "why": why,
                        "region": region, "region_required": required})
    answer = {
        "format": FORMAT,
        "case": case.name,
        "recording": case.name,
        "mismatch": bool(case.effects) or bool(case.outside),
        "what": case.what,
        "effects": entries,
        "allowed_extra_effects": [],
    }
    if case.outside:
        answer["outside"] = [_outside_entry(h, scans_t) for h in case.outside]
    return answer

