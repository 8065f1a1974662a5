#include "sistr/rig/move_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "limit_checks.hpp"
#include "sistr/core/error.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace {

// One axis's trapezoid: ramp up at `accel` to `cruise`, cruise, ramp down, over `duration`,
// covering `distance` (>= 0); a triangle when the cruise phase is empty.
struct Trapezoid {
    double distance = 0.0;
    double cruise = 0.0;
    double accel = 0.0;
    double duration = 0.0;

    // Distance covered t seconds after the start, in [0, distance].
    double Covered(double t) const {
        if (distance == 0.0 || t <= 0.0) return 0.0;
        if (t >= duration) return distance;
        const double ramp = cruise / accel;
        double s = 0.0;
        if (t < ramp) {
            s = 0.5 * accel * t * t;
        } else if (t <= duration - ramp) {
            s = 0.5 * accel * ramp * ramp + cruise * (t - ramp);
        } else {
            const double left = duration - t;
            s = distance - 0.5 * accel * left * left;
        }
        return std::clamp(s, 0.0, distance);
    }
};

// Shortest time for `distance` from rest to rest: T = d / v + v / a when the axis reaches v
// (d > v^2 / a), else the triangle T = 2 sqrt(d / a).
double MinimumTime(double distance, double v, double a) {
    if (distance > v * v / a) return distance / v + v / a;
    return 2.0 * std::sqrt(distance / a);
}

Trapezoid FastestTrapezoid(double distance, double v, double a) {
    if (distance > v * v / a) return {distance, v, a, distance / v + v / a};
    return {distance, std::sqrt(distance * a), a, 2.0 * std::sqrt(distance / a)};
}

// The trapezoid with ramps at `a` that covers `distance` in exactly `duration`
// (duration >= MinimumTime): d = v (T - v / a), solved for the smaller root in its
// cancellation-free form v = 2 d / (T + sqrt(T^2 - 4 d / a)).
Trapezoid TrapezoidOver(double distance, double duration, double a) {
    const double discriminant = std::max(0.0, duration * duration - 4.0 * distance / a);
    const double cruise = 2.0 * distance / (duration + std::sqrt(discriminant));
    return {distance, cruise, a, duration};
}

void RequireInReach(const Pose& pose, const RigLimits& limits, const char* which) {
    for (Axis axis : kAllAxes) {
        const AxisLimits& l = limits[axis];
        const double value = pose[axis];
        if (!std::isfinite(value) || value < l.min_position || value > l.max_position) {
            std::ostringstream msg;
            msg << "move planner: the " << which << " pose's " << AxisName(axis) << " = "
                << std::fixed;
            msg.precision(3);
            msg << value << " " << AxisUnit(axis) << " is outside the reach " << l.min_position
                << " .. " << l.max_position << " " << AxisUnit(axis);
            throw Error(msg.str());
        }
    }
}

}  // namespace

Trajectory PlanMove(const Pose& from, const Pose& to, const RigLimits& limits, double t0,
                    double period_s) {
    detail::ValidateLimits(limits);
    if (!std::isfinite(period_s) || !(period_s > 0.0) || !std::isfinite(t0)) {
        std::ostringstream msg;
        msg << "move planner: need a finite start time and a sampling period > 0 (got t0=" << t0
            << " s, period " << period_s << " s)";
        throw Error(msg.str());
    }
    RequireInReach(from, limits, "start");
    RequireInReach(to, limits, "target");

    double duration = 0.0;
    for (Axis axis : kAllAxes) {
        const AxisLimits& l = limits[axis];
        duration = std::max(duration, MinimumTime(std::abs(to[axis] - from[axis]), l.max_speed,
                                                  l.max_acceleration));
    }
    if (duration == 0.0) return {{t0, from}};

    // Every axis stretched to the slowest one's duration, so all arrive together; an axis that
    // would then cruise below its minimum speed (which the drive ignores) moves at its minimum
    // speed instead and holds once there.
    std::array<Trapezoid, kAxisCount> profiles{};
    for (Axis axis : kAllAxes) {
        const AxisLimits& l = limits[axis];
        const double distance = std::abs(to[axis] - from[axis]);
        Trapezoid profile = TrapezoidOver(distance, duration, l.max_acceleration);
        if (distance > 0.0 && profile.cruise < l.min_speed) {
            profile = FastestTrapezoid(distance, l.min_speed, l.max_acceleration);
        }
        profiles[Index(axis)] = profile;
    }

    auto pose_at = [&](double t) {
        Pose pose;
        for (Axis axis : kAllAxes) {
            const double low = std::min(from[axis], to[axis]);
            const double high = std::max(from[axis], to[axis]);
            const double direction = to[axis] >= from[axis] ? 1.0 : -1.0;
            const double covered = profiles[Index(axis)].Covered(t);
            pose[axis] = std::clamp(from[axis] + direction * covered, low, high);
        }
        return pose;
    };

    Trajectory plan{{t0, from}};
    // A sample closer to the end than this would make a segment too short to difference well.
    const double end_margin = 1e-6 * period_s;
    for (std::size_t k = 1;; ++k) {
        const double elapsed = static_cast<double>(k) * period_s;
        if (elapsed >= duration - end_margin) break;
        plan.push_back({t0 + elapsed, pose_at(elapsed)});
    }
    if (t0 + duration > plan.back().t) {
        plan.push_back({t0 + duration, to});
    } else {
        plan.back().pose = to;  // a move shorter than the clock's resolution at t0
    }
    // At coarse periods a segment straddling the start or end of a cruise near the minimum
    // speed can average below it for longer than the stiction tolerance; refuse rather than
    // hand back a move the rig would not follow.
    const std::vector<LimitViolation> left = CheckTrajectory(plan, limits);
    if (!left.empty()) {
        std::ostringstream msg;
        msg << "move planner: sampled every " << period_s << " s the move is not flyable ("
            << left.front().Describe() << "); plan at the loop period (e.g. 0.01 s)";
        throw Error(msg.str());
    }
    return plan;
}

}  // namespace sistr::rig
