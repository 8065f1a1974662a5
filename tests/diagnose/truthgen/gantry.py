"""The gantry: commanded setpoints, the true carriage motion, and the encoders.

Nominal (recording-format.md section 5): each axis follows its setpoint with no lag beyond one
rig sample (here: no lag at all), within the velocity ranges of the seed paper's Table 1, and
the encoders read the true pose plus Gaussian noise (0.001 m, 0.001 rad). The axis effects of
section 6 (servo_lag, velocity_limit, stiction) act on one named axis of the true motion; the
encoders show it and the scans are taken from it, since the carriage really is there.
"""
import numpy as np

AXES = ("x", "y", "z", "roll", "pitch", "yaw")
LINEAR_AXES = ("x", "y", "z")
# Seed paper, Table 1: velocity range of each linear axis (m/s).
TABLE1_SPEED_RANGE = {"x": (0.012, 0.61), "y": (0.019, 0.61), "z": (0.021, 0.61)}
MAX_ANGULAR_RATE = 0.6  # rad/s; the paper gives none, kept modest
ENCODER_SD = (0.001, 0.001, 0.001, 0.001, 0.001, 0.001)
RIG_PERIOD_S = 0.01     # 100 Hz rig samples
SIM_PERIOD_S = 0.001    # the true motion is integrated ten times finer than the rig samples
AXIS_EFFECTS = ("servo_lag", "velocity_limit", "stiction")


class Trajectory:
    """Piecewise-linear setpoint: knots (t, pose), built from moves at given speeds and holds."""

    def __init__(self, start_pose):
        self.knots = [(0.0, np.asarray(start_pose, float))]

    @property
    def end_s(self):
        return self.knots[-1][0]

    def hold(self, seconds):
        t, pose = self.knots[-1]
        self.knots.append((t + seconds, pose.copy()))
        return self

    def move(self, speed=None, rate=None, **targets):
        """Moves the named axes to their targets together; linear axes at `speed` (m/s) for the
        longest of them, angles at `rate` (rad/s)."""
        t, pose = self.knots[-1]
        new = pose.copy()
        duration = 0.0
        for name, value in targets.items():
            k = AXES.index(name)
            new[k] = value
            limit = speed if name in LINEAR_AXES else rate
            duration = max(duration, abs(value - pose[k]) / limit)
        self.knots.append((t + duration, new))
        return self

    def segment_speeds(self, axis):
        """|velocity| of each segment on an axis."""
        k = AXES.index(axis)
        return [abs(b[1][k] - a[1][k]) / (b[0] - a[0])
                for a, b in zip(self.knots, self.knots[1:]) if b[0] > a[0]]

    def sample(self, t):
        times = np.array([k[0] for k in self.knots])
        poses = np.array([k[1] for k in self.knots])
        return np.stack([np.interp(t, times, poses[:, k]) for k in range(6)], axis=1)


def validate(trajectory, duration_s, axis_effect):
    """Commanded speeds inside Table 1 (zero or within the range), so that the nominal axes
    move as commanded; an axis with stiction may be commanded below its v_min on purpose."""
    if trajectory.end_s > duration_s + 1e-9:
        raise ValueError(f"trajectory lasts {trajectory.end_s:.2f} s, recording {duration_s} s")
    for axis in AXES:
        for v in trajectory.segment_speeds(axis):
            if v < 1e-12:
                continue
            if axis in LINEAR_AXES:
                lo, hi = TABLE1_SPEED_RANGE[axis]
                if not lo <= v <= hi + 1e-9:
                    raise ValueError(f"axis {axis}: commanded {v:.4f} m/s outside Table 1 "
                                     f"[{lo}, {hi}]")
            elif v > MAX_ANGULAR_RATE:
                raise ValueError(f"axis {axis}: commanded {v:.3f} rad/s above {MAX_ANGULAR_RATE}")
    if axis_effect and axis_effect["axis"] not in LINEAR_AXES:
        raise ValueError("axis effects are generated on x, y or z only")


def _servo_lag(cmd, tau_s):
    """First-order lag dx/dt = (cmd - x) / tau, exact for a setpoint held over each step."""
    gain = 1.0 - np.exp(-SIM_PERIOD_S / tau_s)
    x = np.empty_like(cmd)
    x[0] = cmd[0]
    for k in range(1, len(cmd)):
        x[k] = x[k - 1] + gain * (cmd[k] - x[k - 1])
    return x


def _velocity_limit(cmd, v_max):
    step = v_max * SIM_PERIOD_S
    x = np.empty_like(cmd)
    x[0] = cmd[0]
    for k in range(1, len(cmd)):
        x[k] = x[k - 1] + min(max(cmd[k] - x[k - 1], -step), step)
    return x


def _stiction(cmd, v_min):
    """The axis integrates the commanded velocity only where its magnitude reaches v_min:
    slower commanded motion does not move it (and the position it missed stays missed)."""
    v = np.diff(cmd) / SIM_PERIOD_S
    moved = np.where(np.abs(v) >= v_min, v * SIM_PERIOD_S, 0.0)
    return cmd[0] + np.concatenate([[0.0], np.cumsum(moved)])


class GantryTruth:
    """The true motion on a fine grid, the rig samples and the encoders."""

    def __init__(self, trajectory, duration_s, axis_effect, rng):
        validate(trajectory, duration_s, axis_effect)
        n_sim = int(round(duration_s / SIM_PERIOD_S)) + 1
        self.t_sim = np.arange(n_sim) * SIM_PERIOD_S
        self.cmd_sim = trajectory.sample(self.t_sim)
        self.true_sim = self.cmd_sim.copy()
        self.axis_effect = axis_effect
        if axis_effect:
            k = AXES.index(axis_effect["axis"])
            cmd = self.cmd_sim[:, k]
            if axis_effect["name"] == "servo_lag":
                self.true_sim[:, k] = _servo_lag(cmd, axis_effect["time_constant_s"])
            elif axis_effect["name"] == "velocity_limit":
                self.true_sim[:, k] = _velocity_limit(cmd, axis_effect["v_max"])
            elif axis_effect["name"] == "stiction":
                self.true_sim[:, k] = _stiction(cmd, axis_effect["v_min"])
            else:
                raise ValueError(f"not an axis effect: {axis_effect['name']}")
        step = int(round(RIG_PERIOD_S / SIM_PERIOD_S))
        self.t_rig = self.t_sim[::step]
        self.cmd_rig = self.cmd_sim[::step]
        self.enc_rig = self.true_sim[::step] + rng.normal(0.0, ENCODER_SD, (len(self.t_rig), 6))

    def true_pose(self, t):
        return np.stack([np.interp(t, self.t_sim, self.true_sim[:, k]) for k in range(6)], axis=1)

    def affected_span(self, threshold=0.003):
        """Time span over which the effect axis is off its setpoint by more than 3 encoder sds."""
        k = AXES.index(self.axis_effect["axis"])
        off = np.abs(self.true_sim[:, k] - self.cmd_sim[:, k]) > threshold
        if not off.any():
            raise ValueError(f"{self.axis_effect['name']} on {self.axis_effect['axis']} never "
                             f"moves the axis {threshold} m off its setpoint: not detectable")
        return float(self.t_sim[off][0]), float(self.t_sim[off][-1])
