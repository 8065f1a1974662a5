#include "limit_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "sistr/core/error.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace detail {

double StictionTolerance(Axis axis) {
    return IsAngular(axis) ? kStictionToleranceRad : kStictionToleranceM;
}

void ValidateLimits(const RigLimits& limits) {
    for (Axis axis : kAllAxes) {
        const AxisLimits& l = limits[axis];
        const bool finite = std::isfinite(l.min_position) && std::isfinite(l.max_position) &&
                            std::isfinite(l.min_speed) && std::isfinite(l.max_speed) &&
                            std::isfinite(l.max_acceleration);
        if (!finite || l.min_position > l.max_position || l.min_speed < 0.0 ||
            l.max_speed <= l.min_speed || l.max_acceleration <= 0.0) {
            std::ostringstream msg;
            msg << "rig limits of axis " << AxisName(axis) << ": need finite min_position <= "
                << "max_position, 0 <= min_speed < max_speed and max_acceleration > 0 (got "
                << l.min_position << ".." << l.max_position << ", speed " << l.min_speed << ".."
                << l.max_speed << ", acceleration " << l.max_acceleration << ")";
            throw Error(msg.str());
        }
    }
}

void ValidateTrajectory(const Trajectory& trajectory, std::string_view what) {
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const TimedPose& sample = trajectory[i];
        auto fail = [&](const std::string& problem) {
            std::ostringstream msg;
            msg << what << " sample " << i << " (t=" << sample.t << " s): " << problem;
            throw Error(msg.str());
        };
        if (!std::isfinite(sample.t)) fail("time is not finite");
        if (i > 0 && !(sample.t > trajectory[i - 1].t)) {
            std::ostringstream problem;
            problem << "time does not increase (sample " << i - 1
                    << " is at t=" << trajectory[i - 1].t << " s)";
            fail(problem.str());
        }
        for (Axis axis : kAllAxes) {
            if (!std::isfinite(sample.pose[axis])) {
                fail(std::string(AxisName(axis)) + " is not finite");
            }
        }
    }
}

std::vector<double> Times(const Trajectory& trajectory) {
    std::vector<double> t(trajectory.size());
    for (std::size_t i = 0; i < trajectory.size(); ++i) t[i] = trajectory[i].t;
    return t;
}

std::vector<double> AxisPositions(const Trajectory& trajectory, Axis axis) {
    std::vector<double> p(trajectory.size());
    for (std::size_t i = 0; i < trajectory.size(); ++i) p[i] = trajectory[i].pose[axis];
    return p;
}

std::vector<double> SegmentSpeeds(const std::vector<double>& t, const std::vector<double>& p) {
    std::vector<double> v(p.size() < 2 ? 0 : p.size() - 1);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = (p[k + 1] - p[k]) / (t[k + 1] - t[k]);
    return v;
}

double SpeedChangeInterval(const std::vector<double>& t, std::size_t sample) {
    return 0.5 * (t[sample + 1] - t[sample - 1]);
}

std::vector<CreepRun> FindCreepRuns(const std::vector<double>& t, const std::vector<double>& p,
                                    const AxisLimits& limits, Axis axis) {
    const std::vector<double> v = SegmentSpeeds(t, p);
    auto creeping = [&](double speed) {
        return std::abs(speed) > kSpeedTolerance &&
               std::abs(speed) < limits.min_speed - kSpeedTolerance;
    };
    std::vector<CreepRun> runs;
    std::size_t k = 0;
    while (k < v.size()) {
        if (!creeping(v[k])) {
            ++k;
            continue;
        }
        std::size_t last = k;
        while (last + 1 < v.size() && creeping(v[last + 1])) ++last;
        double excursion = 0.0;
        double path = 0.0;
        for (std::size_t j = k; j <= last; ++j) {
            excursion = std::max(excursion, std::abs(p[j + 1] - p[k]));
            path += std::abs(p[j + 1] - p[j]);
        }
        if (excursion > StictionTolerance(axis)) {
            runs.push_back({k, last, path / (t[last + 1] - t[k])});
        }
        k = last + 1;
    }
    return runs;
}

}  // namespace detail

namespace {

// Collapses consecutive offending samples (or segments) of one kind into one violation at the
// first of them, carrying the worst value, so a long excursion is one line, not thousands.
class RunCollector {
  public:
    RunCollector(Axis axis, LimitKind kind, std::vector<LimitViolation>& out)
        : axis_(axis), kind_(kind), out_(out) {}
    ~RunCollector() { Flush(); }
    RunCollector(const RunCollector&) = delete;
    RunCollector& operator=(const RunCollector&) = delete;

    // `excess` is how far beyond `limit` the value lies (> 0); runs break on a gap in `index`
    // or a change of the broken limit (above the reach, then below it).
    void Add(std::size_t index, double t, double value, double limit, double excess) {
        if (!open_ || index != last_index_ + 1 || open_->limit != limit) {
            Flush();
            open_ = LimitViolation{t, axis_, kind_, value, limit, false};
            worst_excess_ = excess;
        } else if (excess > worst_excess_) {
            open_->value = value;
            worst_excess_ = excess;
        }
        last_index_ = index;
    }

    void Flush() {
        if (open_) out_.push_back(*open_);
        open_.reset();
    }

  private:
    Axis axis_;
    LimitKind kind_;
    std::vector<LimitViolation>& out_;
    std::optional<LimitViolation> open_;
    std::size_t last_index_ = 0;
    double worst_excess_ = 0.0;
};

void CheckAxis(const std::vector<double>& t, const std::vector<double>& p, Axis axis,
               const AxisLimits& limits, std::vector<LimitViolation>& out) {
    using namespace detail;
    {
        RunCollector runs(axis, LimitKind::kPosition, out);
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p[i] > limits.max_position + kPositionTolerance) {
                runs.Add(i, t[i], p[i], limits.max_position, p[i] - limits.max_position);
            } else if (p[i] < limits.min_position - kPositionTolerance) {
                runs.Add(i, t[i], p[i], limits.min_position, limits.min_position - p[i]);
            }
        }
    }
    const std::vector<double> v = SegmentSpeeds(t, p);
    {
        RunCollector runs(axis, LimitKind::kSpeedAboveMax, out);
        for (std::size_t k = 0; k < v.size(); ++k) {
            const double speed = std::abs(v[k]);
            if (speed > limits.max_speed + kSpeedTolerance) {
                runs.Add(k, t[k], speed, limits.max_speed, speed - limits.max_speed);
            }
        }
    }
    {
        RunCollector runs(axis, LimitKind::kAcceleration, out);
        for (std::size_t i = 1; i < v.size(); ++i) {
            const double a = std::abs(v[i] - v[i - 1]) / SpeedChangeInterval(t, i);
            if (a > limits.max_acceleration + kAccelerationTolerance) {
                runs.Add(i, t[i], a, limits.max_acceleration, a - limits.max_acceleration);
            }
        }
    }
    for (const CreepRun& run : FindCreepRuns(t, p, limits, axis)) {
        out.push_back({t[run.first_segment], axis, LimitKind::kSpeedBelowMin, run.mean_speed,
                       limits.min_speed, false});
    }
}

}  // namespace

std::vector<LimitViolation> CheckTrajectory(const Trajectory& setpoints, const RigLimits& limits) {
    detail::ValidateLimits(limits);
    detail::ValidateTrajectory(setpoints, "setpoint trajectory");
    const std::vector<double> t = detail::Times(setpoints);
    std::vector<LimitViolation> violations;
    for (Axis axis : kAllAxes) {
        CheckAxis(t, detail::AxisPositions(setpoints, axis), axis, limits[axis], violations);
    }
    std::stable_sort(violations.begin(), violations.end(),
                     [](const LimitViolation& a, const LimitViolation& b) {
                         if (a.t != b.t) return a.t < b.t;
                         return Index(a.axis) < Index(b.axis);
                     });
    return violations;
}

}  // namespace sistr::rig
