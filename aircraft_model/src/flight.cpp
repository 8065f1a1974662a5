// Fly(): the flight orchestrator. Validate the plan, trim the aircraft in hover at the start,
// then integrate the dynamics with the plan's pilot (raw sticks, velocity autopilot or waypoint
// follower) in charge, sampling the pose at the output period.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "plan_validation.hpp"
#include "sistr/aircraft_model/autopilot.hpp"
#include "sistr/aircraft_model/flight_plan.hpp"
#include "sistr/aircraft_model/hover_trim.hpp"
#include "sistr/aircraft_model/rotorcraft_dynamics.hpp"
#include "sistr/aircraft_model/rotorcraft_params.hpp"
#include "sistr/core/error.hpp"
#include "waypoint_follower.hpp"

namespace sistr::aircraft {
namespace {

// Who holds the sticks: the inputs for [t, t + dt), and whether the plan is complete at t.
class Pilot {
  public:
    virtual ~Pilot() = default;
    virtual StickInputs Update(double t_s, const RotorcraftState& state, double dt_s) = 0;
    virtual bool Done(double t_s) const = 0;
};

// Index of the entry in force at t (entries held until the next one), or -1 before the first.
template <typename Entries>
int ActiveEntry(const Entries& entries, double t_s) {
    int active = -1;
    for (std::size_t i = 0; i < entries.size() && entries[i].t <= t_s; ++i) {
        active = static_cast<int>(i);
    }
    return active;
}

class StickPilot : public Pilot {
  public:
    StickPilot(const FlightPlan& plan, const StickInputs& trim) : plan_(plan), trim_(trim) {}
    StickInputs Update(double t_s, const RotorcraftState&, double) override {
        const int i = ActiveEntry(plan_.sticks, t_s);
        return i < 0 ? trim_ : plan_.sticks[i].inputs;  // trimmed hover until the first entry
    }
    bool Done(double t_s) const override { return t_s >= plan_.duration_s; }

  private:
    const FlightPlan& plan_;
    StickInputs trim_;
};

class VelocityPilot : public Pilot {
  public:
    VelocityPilot(const FlightPlan& plan, const RotorcraftParams& params)
        : plan_(plan), autopilot_(params), yaw_rad_(plan.start_yaw_rad) {}
    StickInputs Update(double t_s, const RotorcraftState& state, double dt_s) override {
        const int i = ActiveEntry(plan_.velocities, t_s);
        VelocityTarget target;  // hover until the first entry
        if (i >= 0) {
            target.velocity_mps = plan_.velocities[i].velocity_mps;
            target.yaw_rate_radps = plan_.velocities[i].yaw_rate_radps;
        }
        target.yaw_rad = yaw_rad_;
        yaw_rad_ += target.yaw_rate_radps * dt_s;  // the heading reference the rate sweeps
        return autopilot_.Update(state, target, dt_s);
    }
    bool Done(double t_s) const override { return t_s >= plan_.duration_s; }

  private:
    const FlightPlan& plan_;
    Autopilot autopilot_;
    double yaw_rad_;
};

class WaypointPilot : public Pilot {
  public:
    WaypointPilot(const FlightPlan& plan, const RotorcraftParams& params)
        : duration_s_(plan.duration_s), follower_(plan.waypoints, params, plan.start_position_m) {}
    StickInputs Update(double t_s, const RotorcraftState& state, double dt_s) override {
        return follower_.Update(t_s, state, dt_s);
    }
    bool Done(double t_s) const override {
        return duration_s_ > 0.0 ? t_s >= duration_s_ : follower_.Finished();
    }

  private:
    double duration_s_;
    WaypointFollower follower_;
};

std::unique_ptr<Pilot> MakePilot(const FlightPlan& plan, const RotorcraftParams& params,
                                 const StickInputs& trim) {
    switch (plan.mode) {
        case FlightMode::kSticks:
            return std::make_unique<StickPilot>(plan, trim);
        case FlightMode::kVelocities:
            return std::make_unique<VelocityPilot>(plan, params);
        case FlightMode::kWaypoints:
            return std::make_unique<WaypointPilot>(plan, params);
    }
    throw Error("unknown FlightMode");
}

// The first time after t at which the plan changes its inputs (steps end exactly there).
double NextEvent(const FlightPlan& plan, double t_s) {
    double next = std::numeric_limits<double>::infinity();
    const auto consider = [&](double event_t) {
        if (event_t > t_s + 1e-12) next = std::min(next, event_t);
    };
    if (plan.mode == FlightMode::kSticks) {
        for (const StickStep& s : plan.sticks) consider(s.t);
    } else if (plan.mode == FlightMode::kVelocities) {
        for (const VelocityCommand& c : plan.velocities) consider(c.t);
    }
    return next;
}

TimedPose Sample(double t_s, const RotorcraftState& s) {
    // Heading reported continuous (not wrapped at +-pi): trajectories are interpolated and
    // differentiated per component, and the rig's yaw axis turns through the same angle.
    return {t_s, Pose::FromXyzRpy(s.position_m.x(), s.position_m.y(), s.position_m.z(), s.roll_rad,
                                  s.pitch_rad, s.yaw_rad)};
}

}  // namespace

Trajectory Fly(const FlightPlan& plan, const RotorcraftParams& params,
               const FlightOptions& options) {
    ValidateOptions(options);
    ValidatePlan(plan);
    const RotorcraftDynamics dynamics(params);
    const HoverTrim trim = ComputeHoverTrim(params, plan.start_position_m, plan.start_yaw_rad);
    const std::unique_ptr<Pilot> pilot = MakePilot(plan, params, trim.inputs);

    RotorcraftState state = trim.state;
    Trajectory poses{Sample(0.0, state)};
    double t = 0.0;
    long output_index = 1;
    while (true) {
        const double next_output = static_cast<double>(output_index) * options.output_period_s;
        const double h =
            std::min({options.integration_step_s, next_output - t, NextEvent(plan, t) - t});
        const StickInputs inputs = pilot->Update(t, state, h);
        state = dynamics.Step(state, inputs, h);
        t = (h == next_output - t) ? next_output : t + h;
        if (!state.position_m.allFinite() || !state.velocity_mps.allFinite()) {
            throw Error("flight diverged at t = " + std::to_string(t) + " s");
        }
        if (t == next_output) {
            poses.push_back(Sample(t, state));
            ++output_index;
            if (pilot->Done(t + 1e-9)) break;
        }
    }
    return poses;
}

Trajectory Fly(const FlightPlan& plan, const FlightOptions& options) {
    return Fly(plan, RotorcraftParams::Sr100(), options);
}

}  // namespace sistr::aircraft
