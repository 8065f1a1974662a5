"""The catalogue: scenes, trajectories, sensors and the effects each recording hides.

Names say the scene and the motion, never the effect (the answer lives elsewhere). Commanded
speeds of nominal axes stay inside Table 1; the axis with stiction gets segments on both sides
of its v_min; the axis with a velocity limit is commanded faster than v_max.
"""
from dataclasses import dataclass, field
import math

from .gantry import Trajectory

DOWN_RPY = [0.0, math.pi / 2, 0.0]
LEVEL_RPY = [0.0, 0.0, 0.0]


@dataclass
class Case:
    name: str
    seed: int
    scene: str
    trajectory: Trajectory
    duration_s: float
    scan_rate_hz: float
    first_scan_s: float
    mount_xyz: list
    mount_rpy: list
    effects: list = field(default_factory=list)
    units: str = "mm"
    fov_deg: float = 180.0
    res_deg: float = 0.5
    max_range_m: float = 8.0
    what: str = ""
    outside: list = field(default_factory=list)   # physics outside the table (outside.py)
    scene_def: dict = None                        # the scene itself, where not SCENES[scene]


def _down(x, y, z=2.1):
    return [x, y, z, 0.0, 0.0, 0.0]


def x_sweep(y, z=2.1, speed=0.35, step_y=1.2):
    return (Trajectory(_down(0.5, y, z)).hold(1.0).move(speed, x=5.2).hold(1.0)
            .move(0.3, y=y + step_y).move(speed, x=0.5).hold(1.0))


def y_sweep(x, z=2.1, speed=0.3, step_x=1.5):
    return (Trajectory(_down(x, 0.5, z)).hold(1.0).move(speed, y=5.0).hold(0.5)
            .move(0.3, x=x + step_x).move(speed, y=0.5).hold(1.0))


def yaw_turns(x, y, z=2.1, rate=0.2):
    return (Trajectory(_down(x, y, z)).hold(1.0).move(rate=rate, yaw=0.8).hold(1.0)
            .move(rate=rate, yaw=-0.8).move(0.3, x=x + 1.5).move(rate=rate, yaw=0.0).hold(1.0))


def level_hold(seconds):
    return Trajectory([1.5, 2.7, 1.0, 0.0, 0.0, 0.0]).hold(seconds)


def level_yaw_sweep(rate=0.3, cycles=2):
    t = Trajectory([1.2, 2.7, 1.0, 0.0, 0.0, 0.0]).hold(1.0)
    for _ in range(cycles):
        t.move(rate=rate, yaw=0.6).hold(0.5).move(rate=rate, yaw=-0.6).hold(0.5)
    return t.move(rate=rate, yaw=0.0).move(0.2, y=2.2).hold(1.0)


def height_moves(x, y, speed_z=0.25):
    return (Trajectory(_down(x, y, 2.2)).hold(1.0).move(speed_z, z=1.6).hold(1.0)
            .move(0.35, x=x + 2.5).move(speed_z, z=2.4).hold(1.0).move(0.35, x=x)
            .move(speed_z, z=2.0).hold(1.0))


def back_and_forth_x(y, speed=0.4, reps=3):
    t = Trajectory(_down(0.8, y)).hold(1.0)
    for _ in range(reps):
        t.move(speed, x=4.8).hold(1.5).move(speed, x=0.8).hold(1.5)
    return t


def fast_axis(axis, lo, hi, speed, reps=2, start=(1.0, 1.0, 2.1)):
    t = Trajectory([*start, 0.0, 0.0, 0.0])
    t.move(0.3, **{axis: lo}).hold(1.0)
    for _ in range(reps):
        t.move(speed, **{axis: hi}).hold(1.5).move(speed, **{axis: lo}).hold(1.5)
    return t


def graded_speeds(axis, lo, hi, speeds, start=(1.0, 1.0, 2.1)):
    """Moves the axis back and forth at each speed in turn: some below v_min, some above."""
    t = Trajectory([*start, 0.0, 0.0, 0.0])
    t.move(0.3, **{axis: lo}).hold(1.0)
    for k, v in enumerate(speeds):
        target = lo + min(hi - lo, v * 6.0) if k % 2 == 0 else lo
        t.move(v, **{axis: target}).hold(1.0)
    return t


def _obscurant(v, t0, t1, beam0, beam1):
    return {"name": "obscurant", "visibility_m": v, "t0": t0, "t1": t1,
            "beam0": beam0, "beam1": beam1}


def _e(name, **params):
    return {"name": name, **params}


def _o(name, **params):
    return {"name": name, **params}


def _deg(d):
    return math.radians(d)


SCENE_WHAT = {
    "urban": "downward scanner over the urban mock-up (boxes, posts, a wire)",
    "urban_b": "downward scanner over a second urban layout with foliage",
    "posts": "downward scanner over posts, low boxes and a wire",
    "board": "level scanner facing a white board 3 m ahead (the characterisation)",
    "room": "level scanner among walls, a board, a pillar and crates",
    "floor": "downward scanner over a bare floor",
}
MOTION_WHAT = {
    "xsweep": "sweeps along x with a step in y", "ysweep": "sweeps along y with a step in x",
    "yawturns": "yaw turns and a move in x", "hold": "holds still",
    "heights": "height changes and moves in x", "yawsweep": "yaw sweeps and a move in y",
    "zgraded": "z moves at graded speeds", "xgraded": "x moves at graded speeds",
    "ygraded": "y moves at graded speeds", "xbackforth": "back and forth along x with holds",
    "xfast": "fast moves along x", "yfast": "fast moves along y", "zfast": "fast moves along z",
}

MOUNT_A = [0.0, 0.0, -0.1]
MOUNT_B = [0.05, 0.0, -0.12]
MOUNT_C = [0.0, 0.03, -0.08]
MOUNT_LEVEL = [0.1, 0.0, 0.05]


def build():
    c = []

    def add(name, seed, scene, traj, duration, rate, first, xyz, rpy, effects=(), **kw):
        """duration None: the trajectory and one more second of hold."""
        if duration is None:
            duration = float(math.ceil(traj.end_s + 1.0))
        motion = MOTION_WHAT[name.split("-")[2]]
        what = (f"{SCENE_WHAT[scene]}; {motion}; {duration:g} s, scans at {rate:g} Hz in "
                f"{kw.get('units', 'mm')}")
        c.append(Case(name, seed, scene, traj, duration, rate, first, list(xyz), list(rpy),
                      list(effects), what=what, **kw))

    # Nothing hidden.
    add("c01-urban-xsweep", 101, "urban", x_sweep(1.2), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY)
    add("c02-urbanb-yawturns", 102, "urban_b", yaw_turns(2.0, 2.5), None, 37.5, 0.0211,
        MOUNT_B, DOWN_RPY)
    add("c03-board-hold", 103, "board", level_hold(30.0), 30.0, 5.0, 0.1, [0, 0, 0], LEVEL_RPY)
    add("c04-posts-heights-cm", 104, "posts", height_moves(1.3, 1.8), None, 10.0, 0.05,
        MOUNT_C, DOWN_RPY, units="cm")
    add("c05-room-yawsweep", 105, "room", level_yaw_sweep(), None, 37.5, 0.009, MOUNT_LEVEL,
        LEVEL_RPY)
    # obscurant, alone and with downwash clearing.
    add("c06-board-hold", 106, "board", level_hold(40.0), 40.0, 5.0, 0.1, [0, 0, 0], LEVEL_RPY,
        [_obscurant(12.0, 10.0, 28.0, 100, 260)])
    add("c07-urban-xsweep", 107, "urban", x_sweep(2.0), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        [_obscurant(7.0, 6.0, 18.0, 40, 320)])
    add("c08-urbanb-xsweep", 108, "urban_b", x_sweep(1.5, speed=0.3), None, 37.5, 0.015,
        MOUNT_B, DOWN_RPY,
        [_obscurant(9.0, 5.0, 20.0, 30, 330), _e("downwash_clearing", half_angle_deg=25.0)])
    add("c09-posts-ysweep", 109, "posts", y_sweep(1.4), None, 37.5, 0.012, MOUNT_C, DOWN_RPY,
        [_obscurant(16.0, 8.0, 22.0, 60, 300), _e("downwash_clearing", half_angle_deg=40.0)])
    # range_bias.
    add("c10-urban-xsweep", 110, "urban", x_sweep(1.0, speed=0.4), None, 37.5, 0.0137,
        MOUNT_A, DOWN_RPY, [_e("range_bias", bias_m=0.032)])
    add("c11-room-yawsweep", 111, "room", level_yaw_sweep(rate=0.25), None, 37.5, 0.02,
        MOUNT_LEVEL, LEVEL_RPY, [_e("range_bias", bias_m=-0.024)])
    add("c12-posts-ysweep", 112, "posts", y_sweep(1.8), None, 37.5, 0.01, MOUNT_C, DOWN_RPY,
        [_e("range_bias", bias_m=0.045), _e("servo_lag", axis="y", time_constant_s=0.15)])
    # range_scale.
    add("c13-urbanb-xsweep", 113, "urban_b", x_sweep(2.2), None, 37.5, 0.0137, MOUNT_B,
        DOWN_RPY, [_e("range_scale", scale=0.012)])
    add("c14-room-yawsweep", 114, "room", level_yaw_sweep(rate=0.35), None, 37.5, 0.013,
        MOUNT_LEVEL, LEVEL_RPY, [_e("range_scale", scale=-0.008)])
    add("c15-urban-zgraded", 115, "urban", graded_speeds("z", 1.7, 2.5, [0.05, 0.07, 0.11, 0.25],
                                                         start=(2.0, 2.4, 2.1)),
        None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        [_e("range_scale", scale=0.018), _e("stiction", axis="z", v_min=0.09)])
    # warmup_drift.
    add("c16-urban-xsweep", 116, "urban", x_sweep(1.6, speed=0.3), None, 37.5, 0.0137, MOUNT_A,
        DOWN_RPY, [_e("warmup_drift", amplitude_m=0.05, time_constant_s=8.0)])
    add("c17-urbanb-xsweep", 117, "urban_b", x_sweep(1.2, speed=0.5), None, 37.5, 0.0173,
        MOUNT_B, DOWN_RPY,
        [_e("pose_latency", latency_s=0.04),
         _e("warmup_drift", amplitude_m=0.035, time_constant_s=14.0)])
    # noise_level.
    add("c18-board-hold", 118, "board", level_hold(30.0), 30.0, 5.0, 0.1, [0, 0, 0], LEVEL_RPY,
        [_e("noise_level", sd_m=0.025)])
    add("c19-urban-ysweep", 119, "urban", y_sweep(1.3), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        [_e("noise_level", sd_m=0.035)])
    add("c20-posts-xsweep", 120, "posts", x_sweep(1.7), None, 37.5, 0.011, MOUNT_C, DOWN_RPY,
        [_e("mount_misalignment", roll=_deg(-1.2), pitch=0.0, yaw=_deg(0.6)),
         _e("noise_level", sd_m=0.03)])
    # mount_misalignment.
    add("c21-urban-xsweep", 121, "urban", x_sweep(1.4), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        [_e("mount_misalignment", roll=_deg(0.8), pitch=0.0, yaw=_deg(1.5))])
    add("c22-posts-xsweep", 122, "posts", x_sweep(1.2), None, 37.5, 0.0137, MOUNT_C, DOWN_RPY,
        [_e("mount_misalignment", roll=0.0, pitch=_deg(2.0), yaw=0.0)])
    # pose_latency.
    add("c23-urban-xsweep", 123, "urban", x_sweep(1.1, speed=0.45), None, 37.5, 0.0137,
        MOUNT_A, DOWN_RPY, [_e("pose_latency", latency_s=0.06)])
    add("c24-room-yawsweep", 124, "room", level_yaw_sweep(rate=0.35), None, 37.5, 0.0137,
        MOUNT_LEVEL, LEVEL_RPY, [_e("pose_latency", latency_s=0.11)])
    # mixed_pixels.
    add("c25-urban-xsweep", 125, "urban", x_sweep(1.5, speed=0.3), None, 37.5, 0.0137, MOUNT_A,
        DOWN_RPY, [_e("mixed_pixels", beam_divergence_rad=0.015)])
    add("c26-posts-ysweep", 126, "posts", y_sweep(1.6), None, 37.5, 0.0137, MOUNT_C, DOWN_RPY,
        [_e("mixed_pixels", beam_divergence_rad=0.028)])
    # servo_lag.
    add("c27-urban-xbackforth", 127, "urban", back_and_forth_x(2.2, reps=2), None, 10.0, 0.05,
        MOUNT_A, DOWN_RPY, [_e("servo_lag", axis="x", time_constant_s=0.25)])
    add("c28-posts-heights", 128, "posts", height_moves(1.5, 2.1), None, 10.0, 0.05, MOUNT_C,
        DOWN_RPY, [_e("servo_lag", axis="z", time_constant_s=0.4)])
    # velocity_limit.
    add("c29-urban-xfast", 129, "urban", fast_axis("x", 0.8, 4.8, 0.5), None, 10.0, 0.05,
        MOUNT_A, DOWN_RPY, [_e("velocity_limit", axis="x", v_max=0.3)])
    add("c30-urbanb-yfast", 130, "urban_b", fast_axis("y", 0.8, 4.6, 0.45, start=(2.7, 1.0, 2.1)),
        None, 37.5, 0.0137, MOUNT_B, DOWN_RPY, [_e("velocity_limit", axis="y", v_max=0.22)])
    add("c31-posts-zfast", 131, "posts", fast_axis("z", 1.6, 2.6, 0.3, start=(3.2, 1.8, 2.1)),
        None, 10.0, 0.05, MOUNT_C, DOWN_RPY,
        [_e("velocity_limit", axis="z", v_max=0.18), _e("noise_level", sd_m=0.022)])
    # stiction.
    add("c32-urban-xgraded", 132, "urban", graded_speeds("x", 0.8, 4.8, [0.05, 0.065, 0.08, 0.12],
                                                         start=(0.8, 2.3, 2.1)),
        None, 10.0, 0.05, MOUNT_A, DOWN_RPY, [_e("stiction", axis="x", v_min=0.072)])
    add("c33-urbanb-ygraded", 133, "urban_b",
        graded_speeds("y", 0.8, 4.8, [0.08, 0.11, 0.15, 0.3], start=(2.7, 0.8, 2.1)),
        None, 37.5, 0.0137, MOUNT_B, DOWN_RPY, [_e("stiction", axis="y", v_min=0.13)])
    # Physics outside the table (outside.py), to tune the identifiability gates on (issue 22
    # part 1): other seeds, magnitudes, scenes and motions than the held-out set's. The answer
    # is no named effect; an empirical term or an unexplained region on the right variable.
    add("c34-urban-xsweep", 134, "urban", x_sweep(1.3), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        outside=[_o("axes_not_square", k=0.02)])
    add("c35-posts-heights", 135, "posts", height_moves(1.4, 1.9), None, 37.5, 0.012, MOUNT_C,
        DOWN_RPY, outside=[_o("range_quadratic", c_per_m=0.006)])
    add("c36-urban-ysweep", 136, "urban", y_sweep(1.5), None, 37.5, 0.0137, MOUNT_A, DOWN_RPY,
        outside=[_o("beam_periodic", amplitude_m=0.022, period_beams=31.0, phase_rad=1.1)])
    add("c37-urbanb-xsweep", 137, "urban_b", x_sweep(1.6, speed=0.3), None, 37.5, 0.015,
        MOUNT_B, DOWN_RPY, outside=[_o("incidence_bias", b_m=0.018)])
    add("c38-posts-xsweep", 138, "posts", x_sweep(1.5), None, 37.5, 0.011, MOUNT_C, DOWN_RPY,
        outside=[_o("carriage_vibration", amplitude_m=0.011, frequency_hz=3.3, phase_rad=0.7)])
    add("c39-room-yawsweep", 139, "room", level_yaw_sweep(rate=0.3), None, 37.5, 0.0137,
        MOUNT_LEVEL, LEVEL_RPY, outside=[_o("thermal_step", step_m=-0.032, t_step_s=11.0)])
    add("c40-urbanb-ysweep", 140, "urban_b", y_sweep(1.2), None, 37.5, 0.0137, MOUNT_B,
        DOWN_RPY, outside=[_o("angle_scale", epsilon=0.01)])
    # The two the issue names: smoke over a scanner that never moves, above a floor with no
    # depth edge (no latency or footprint can show there); and rig axes not square over posts.
    add("c41-floor-hold", 141, "floor", Trajectory(_down(2.5, 2.5)).hold(36.0), 36.0, 37.5,
        0.0137, MOUNT_A, DOWN_RPY, [_obscurant(11.0, 9.0, 27.0, 50, 310)],
        scene_def={"format": "sistr-scene/1", "floor_z": 0.0, "boxes": [], "cylinders": [],
                   "wires": []})
    add("c42-urbanb-xbackforth", 142, "urban_b", back_and_forth_x(2.4, reps=2), None, 37.5,
        0.0137, MOUNT_B, DOWN_RPY, outside=[_o("axes_not_square", k=-0.016)])
    # A still scanner over clutter, in smoke: nothing moves, so a latency has nothing to show.
    add("c43-urbanb-hold", 202, "urban_b", Trajectory(_down(2.6, 2.3, 2.05)).hold(34.0), 34.0,
        37.5, 0.0137, MOUNT_B, DOWN_RPY, [_obscurant(10.0, 7.0, 21.0, 60, 300)])
    return c
