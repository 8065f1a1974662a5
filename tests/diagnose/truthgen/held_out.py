"""The held-out set: cases drawn from a master seed, scored but never tuned on (issue 22).

The catalogue is what `sistr diagnose` was tuned on. This set asks the same questions of
recordings it has not seen: each case draws its scene (a catalogue layout moved and resized,
or a new layout of blocks), its trajectory (sweeps at other speeds and offsets, yaw turns,
holds, height moves; commanded speeds inside Table 1), its scan rate, mount and seed, and the
magnitudes of what it hides from ranges (never the catalogue's values). The plan below fixes
only which effects each case combines: singles of the twelve named effects, pairs, triples,
nulls, and the seven kinds of physics outside the table (outside.py), alone or beside a named
effect. Names give a number, the scene and the motion; the plan's order is shuffled, so the
number says nothing either.
"""
import math

import numpy as np

from . import catalogue as cat
from . import scenes
from .catalogue import Case
from .gantry import Trajectory

MASTER_SEED = 2026_1223

# (named effects, physics outside the table, scene family, motion). Scene families: "down"
# (a downward scanner over urban, urban_b, posts or blocks), "room", "board".
PLAN = [
    # Singles of the named effects (downwash_clearing lives inside an obscurant).
    (["obscurant"], [], "down", "hold"),
    (["obscurant", "downwash_clearing"], [], "down", "ysweep"),
    (["range_bias"], [], "room", "yawsweep"),
    (["range_scale"], [], "down", "xsweep"),
    (["warmup_drift"], [], "down", "ysweep"),
    (["noise_level"], [], "board", "hold"),
    (["mount_misalignment"], [], "down", "xsweep"),
    (["pose_latency"], [], "down", "yawturns"),
    (["mixed_pixels"], [], "down", "ysweep"),
    (["servo_lag"], [], "down", "heights"),
    (["velocity_limit"], [], "down", "yfast"),
    (["stiction"], [], "down", "zgraded"),
    # Pairs.
    (["range_scale", "pose_latency"], [], "room", "yawsweep"),
    (["mount_misalignment", "range_bias"], [], "down", "ysweep"),
    (["obscurant", "servo_lag"], [], "down", "xbackforth"),
    (["warmup_drift", "velocity_limit"], [], "down", "xfast"),
    (["noise_level", "stiction"], [], "down", "ygraded"),
    (["mixed_pixels", "range_bias"], [], "down", "xsweep"),
    # Triples.
    (["range_bias", "range_scale", "servo_lag"], [], "down", "ysweep"),
    (["obscurant", "downwash_clearing", "pose_latency"], [], "down", "xsweep"),
    (["warmup_drift", "mount_misalignment", "noise_level"], [], "down", "xsweep"),
    # Nothing hidden (one in cm).
    ([], [], "down", "xsweep"),
    ([], [], "room", "yawsweep"),
    ([], [], "down", "hold"),
    ([], [], "down", "heights-cm"),
    # Physics outside the table, alone and beside a named effect.
    ([], ["axes_not_square"], "down", "xsweep"),
    ([], ["range_quadratic"], "room", "yawsweep"),
    ([], ["beam_periodic"], "down", "ysweep"),
    ([], ["incidence_bias"], "room", "yawsweep"),
    ([], ["carriage_vibration"], "down", "ysweep"),
    ([], ["thermal_step"], "down", "xsweep"),
    ([], ["angle_scale"], "down", "xsweep"),
    (["range_bias"], ["beam_periodic"], "down", "xsweep"),
    (["servo_lag"], ["thermal_step"], "down", "xbackforth"),
]

DOWN_SCENES = ("urban", "urban_b", "posts", "blocks")
DOWN_MOUNTS = (cat.MOUNT_A, cat.MOUNT_B, cat.MOUNT_C)
SCENE_WHAT = {
    "urban": "downward scanner over the urban mock-up, its boxes and posts moved and resized",
    "urban_b": "downward scanner over the second urban layout (foliage), moved and resized",
    "posts": "downward scanner over the posts layout, moved and resized",
    "blocks": "downward scanner over a new layout of blocks, posts and a wire",
    "room": "level scanner among walls, its board, pillar and crates moved and resized",
    "board": "level scanner facing a white board",
}
MOTION_WHAT = dict(cat.MOTION_WHAT, hold="holds still")
# The motion's axis, for the axis effects.
MOTION_AXIS = {"heights": "z", "yfast": "y", "zgraded": "z", "xbackforth": "x", "xfast": "x",
               "ygraded": "y", "ysweep": "y", "xsweep": "x"}


def _u(rng, lo, hi):
    return float(rng.uniform(lo, hi))


def _sign(rng):
    return 1.0 if rng.random() < 0.5 else -1.0


def _scene(family, rng):
    """(scene tag, scene definition)."""
    if family == "room":
        return "room", scenes.jittered(scenes.ROOM, rng, shift_m=0.25, keep_walls=True)
    if family == "board":
        return "board", scenes.board_at(_u(rng, 2.0, 4.0))
    tag = DOWN_SCENES[int(rng.integers(len(DOWN_SCENES)))]
    if tag == "blocks":
        return tag, scenes.blocks(rng)
    return tag, scenes.jittered(scenes.SCENES[tag], rng)


def _stiction_speeds(v_min, axis):
    """Two commanded speeds that stall and two that move, all inside Table 1."""
    lo = {"x": 0.012, "y": 0.019, "z": 0.021}[axis]
    return [max(lo, 0.5 * v_min), max(lo, 0.8 * v_min), 1.3 * v_min, max(2.0 * v_min, 0.25)]


def _motion(kind, rng, axis_params):
    """The trajectory of a motion kind; axis_params carries a velocity limit's commanded
    speed or stiction's v_min where the case hides one."""
    z = _u(rng, 1.95, 2.25)
    if kind == "xsweep":
        return cat.x_sweep(_u(rng, 0.8, 2.4), z, speed=_u(rng, 0.25, 0.5),
                           step_y=_u(rng, 0.8, 1.5))
    if kind == "ysweep":
        return cat.y_sweep(_u(rng, 0.8, 2.6), z, speed=_u(rng, 0.25, 0.45),
                           step_x=_u(rng, 0.8, 1.6))
    if kind == "yawturns":
        return cat.yaw_turns(_u(rng, 1.5, 2.8), _u(rng, 1.8, 3.2), z, rate=_u(rng, 0.15, 0.35))
    if kind == "yawsweep":
        return cat.level_yaw_sweep(rate=_u(rng, 0.2, 0.4))
    if kind == "heights":
        return cat.height_moves(_u(rng, 1.0, 2.0), _u(rng, 1.5, 3.0), speed_z=_u(rng, 0.15, 0.35))
    if kind == "xbackforth":
        return cat.back_and_forth_x(_u(rng, 1.5, 3.5), speed=_u(rng, 0.3, 0.45), reps=2)
    if kind in ("xfast", "yfast"):
        axis = kind[0]
        start = (1.0, _u(rng, 1.5, 3.5), 2.1) if axis == "x" else (_u(rng, 1.8, 3.5), 1.0, 2.1)
        hi = 4.8 if axis == "x" else 4.6
        return cat.fast_axis(axis, 0.8, hi, axis_params["speed"], start=start)
    if kind in ("zgraded", "ygraded"):
        axis = kind[0]
        speeds = _stiction_speeds(axis_params["v_min"], axis)
        if axis == "z":
            return cat.graded_speeds("z", 1.7, 2.5, speeds,
                                     start=(_u(rng, 1.5, 3.5), _u(rng, 1.5, 3.5), 2.1))
        return cat.graded_speeds("y", 0.8, 4.8, speeds, start=(_u(rng, 1.8, 3.6), 0.8, 2.1))
    raise ValueError(f"unknown motion {kind}")


def _hold(family, rng, seconds):
    if family == "board":
        return cat.level_hold(seconds)
    return Trajectory([_u(rng, 1.5, 4.0), _u(rng, 1.5, 4.0), _u(rng, 1.95, 2.2), 0.0, 0.0,
                       0.0]).hold(seconds)


def _named(name, rng, axis, duration_s):
    """One named effect with magnitudes drawn from ranges around (never at) the catalogue's."""
    if name == "obscurant":
        t0 = _u(rng, 3.0, max(3.5, 0.3 * duration_s))
        t1 = min(t0 + _u(rng, 8.0, 15.0), duration_s - 3.0)
        return {"name": name, "visibility_m": round(_u(rng, 6.0, 18.0), 2), "t0": round(t0, 2),
                "t1": round(t1, 2), "beam0": int(rng.integers(20, 101)),
                "beam1": int(rng.integers(260, 341))}
    if name == "downwash_clearing":
        return {"name": name, "half_angle_deg": round(_u(rng, 18.0, 40.0), 1)}
    if name == "range_bias":
        return {"name": name, "bias_m": round(_sign(rng) * _u(rng, 0.02, 0.05), 4)}
    if name == "range_scale":
        return {"name": name, "scale": round(_sign(rng) * _u(rng, 0.007, 0.02), 4)}
    if name == "warmup_drift":
        return {"name": name, "amplitude_m": round(_u(rng, 0.03, 0.06), 4),
                "time_constant_s": round(_u(rng, 6.0, min(14.0, duration_s / 2.5)), 2)}
    if name == "noise_level":
        return {"name": name, "sd_m": round(_u(rng, 0.018, 0.04), 4)}
    if name == "mount_misalignment":
        while True:
            angles = {"roll": _sign(rng) * _u(rng, 0.8, 2.0) if rng.random() < 0.6 else 0.0,
                      "pitch": _sign(rng) * _u(rng, 0.8, 2.0) if rng.random() < 0.6 else 0.0,
                      "yaw": _sign(rng) * _u(rng, 0.5, 1.8) if rng.random() < 0.7 else 0.0}
            if any(angles.values()):
                break
        return {"name": name, **{k: round(math.radians(v), 6) for k, v in angles.items()}}
    if name == "pose_latency":
        return {"name": name, "latency_s": round(_u(rng, 0.035, 0.12), 4)}
    if name == "mixed_pixels":
        return {"name": name, "beam_divergence_rad": round(_u(rng, 0.012, 0.03), 4)}
    if name == "servo_lag":
        return {"name": name, "axis": axis, "time_constant_s": round(_u(rng, 0.12, 0.45), 3)}
    raise ValueError(f"draw {name} with its trajectory")


def _outside(name, rng, duration_s):
    """One kind of physics outside the table, with a magnitude well above the noise."""
    if name == "axes_not_square":
        return {"name": name, "k": round(_sign(rng) * _u(rng, 0.012, 0.025), 4)}
    if name == "range_quadratic":
        return {"name": name, "c_per_m": round(_u(rng, 0.004, 0.007), 5)}
    if name == "beam_periodic":
        return {"name": name, "amplitude_m": round(_u(rng, 0.015, 0.03), 4),
                "period_beams": round(_u(rng, 18.0, 60.0), 2),
                "phase_rad": round(_u(rng, 0.0, 2 * math.pi), 3)}
    if name == "incidence_bias":
        return {"name": name, "b_m": round(_u(rng, 0.012, 0.025), 4)}
    if name == "carriage_vibration":
        return {"name": name, "amplitude_m": round(_u(rng, 0.008, 0.015), 4),
                "frequency_hz": round(_u(rng, 2.0, 4.5), 3),
                "phase_rad": round(_u(rng, 0.0, 2 * math.pi), 3)}
    if name == "thermal_step":
        return {"name": name, "step_m": round(_sign(rng) * _u(rng, 0.025, 0.045), 4),
                "t_step_s": round(_u(rng, 0.35, 0.65) * duration_s, 2)}
    if name == "angle_scale":
        return {"name": name, "epsilon": round(_sign(rng) * _u(rng, 0.006, 0.012), 5)}
    raise ValueError(f"unknown kind {name}")


def _case(number, plan, rng, master_seed):
    named, hidden, family, motion = plan
    units = "cm" if motion.endswith("-cm") else "mm"
    motion = motion.removesuffix("-cm")
    tag, scene = _scene(family, rng)
    axis = MOTION_AXIS.get(motion)
    axis_params = {}
    effects = []
    if "velocity_limit" in named:
        v_max = _u(rng, 0.15, 0.3)
        axis_params["speed"] = _u(rng, v_max + 0.12, 0.58)
        effects.append({"name": "velocity_limit", "axis": axis, "v_max": round(v_max, 4)})
    if "stiction" in named:
        axis_params["v_min"] = round(_u(rng, 0.06, 0.14), 4)
        effects.append({"name": "stiction", "axis": axis, "v_min": axis_params["v_min"]})
    if motion == "hold":
        duration = float(rng.integers(30, 41))
        trajectory = _hold(family, rng, duration)
        rate = 5.0 if family == "board" else 10.0
    else:
        trajectory = _motion(motion, rng, axis_params)
        duration = float(math.ceil(trajectory.end_s + 1.0))
        slow = motion in ("heights", "xbackforth", "xfast", "yfast", "zgraded", "ygraded")
        rate = 10.0 if slow else 37.5
    for name in named:
        if name not in ("velocity_limit", "stiction"):
            effects.append(_named(name, rng, axis, duration))
    order = {n: k for k, n in enumerate(named)}
    effects.sort(key=lambda e: order[e["name"]])
    if family in ("room", "board"):
        mount_xyz = list(cat.MOUNT_LEVEL) if family == "room" else [0.0, 0.0, 0.0]
        mount_rpy = list(cat.LEVEL_RPY)
    else:
        mount_xyz = list(DOWN_MOUNTS[int(rng.integers(len(DOWN_MOUNTS)))])
        mount_rpy = list(cat.DOWN_RPY)
    name = f"h{number:02d}-{tag.replace('_', '')}-{motion}" + ("-cm" if units == "cm" else "")
    what = (f"{SCENE_WHAT[tag]}; {MOTION_WHAT[motion]}; {duration:g} s, scans at {rate:g} Hz "
            f"in {units} (held-out set, master seed {master_seed})")
    return Case(name, int(rng.integers(1, 2**31)), tag, trajectory, duration, rate,
                round(_u(rng, 0.009, 0.1), 4), mount_xyz, mount_rpy, effects, units=units,
                what=what, outside=[_outside(n, rng, duration) for n in hidden],
                scene_def=scene)


def build(master_seed=MASTER_SEED):
    """The held-out cases, reproducible from the master seed."""
    rng = np.random.default_rng(master_seed)
    order = rng.permutation(len(PLAN))
    return [_case(k + 1, PLAN[i], rng, master_seed) for k, i in enumerate(order)]
