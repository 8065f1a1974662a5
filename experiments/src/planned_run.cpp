#include "sistr/experiments/planned_run.hpp"

#include <algorithm>

#include "sistr/rig/linear_move.hpp"
#include "sistr/rig/rig_limits.hpp"
#include "sistr/sensor/lms_emulator.hpp"

namespace sistr::experiments {
namespace {

void AppendAfter(Trajectory& out, const Trajectory& piece) {
    for (const TimedPose& p : piece) {
        if (out.empty() || p.t > out.back().t + 1e-12) out.push_back(p);
    }
}

void AppendHold(Trajectory& out, double hold_s) {
    if (hold_s > 0.0) out.push_back({out.back().t + hold_s, out.back().pose});
}

// The approach to the flight's first pose, then the flight itself from the time it is reached.
// Limits are checked on the whole path afterwards, so the mapping here only scales and offsets.
void AppendFlight(Trajectory& out, const FlightLeg& leg, double period_s,
                  double acceleration_mps2) {
    rig::WorkspaceMapping transform = leg.mapping;
    transform.clip = false;
    const Trajectory flown = rig::MapToWorkspace(aircraft::Fly(leg.plan, leg.options), transform,
                                                 rig::RigLimits::Sistr())
                                 .setpoints;
    if (flown.empty()) return;
    AppendAfter(out,
                rig::PlanLinearMove(out.back().pose, flown.front().pose, leg.approach_speed_mps,
                                    acceleration_mps2, out.back().t, period_s));
    const double t0 = out.back().t - flown.front().t;
    for (const TimedPose& p : flown) {
        if (p.t + t0 > out.back().t + 1e-12) out.push_back({p.t + t0, p.pose});
    }
}

}  // namespace

bool PlannedRun::Flyable() const {
    return std::none_of(violations.begin(), violations.end(),
                        [](const rig::LimitViolation& v) { return !v.clipped; });
}

Trajectory BuildSweepTrajectory(const SweepPath& path, double period_s, double scan_period_s,
                                std::vector<ObscurantChange>* obscurants) {
    Trajectory out{{0.0, path.start}};
    AppendHold(out, path.initial_hold_s);
    for (const SweepStep& step : path.steps) {
        switch (step.kind) {
            case SweepStep::Kind::kMove:
                AppendAfter(
                    out, rig::PlanLinearMove(out.back().pose, step.move.pose, step.move.speed_mps,
                                             path.acceleration_mps2, out.back().t, period_s));
                AppendHold(out, step.move.hold_s);
                break;
            case SweepStep::Kind::kHold:
                AppendHold(out, step.hold_s);
                break;
            case SweepStep::Kind::kRecordScans:
                // One scan more than asked: the first may complete just before the hold began.
                AppendHold(out, (step.scans + 1) * scan_period_s);
                break;
            case SweepStep::Kind::kFly:
                AppendFlight(out, step.flight, period_s, path.acceleration_mps2);
                break;
            case SweepStep::Kind::kObscurant:
                if (obscurants != nullptr) {
                    ObscurantChange change{out.back().t, step.obscurant};
                    change.obscurant.ignite_s += change.t_s;  // a candle lights when its step comes
                    obscurants->push_back(change);
                }
                break;
        }
    }
    return out;
}

PlannedRun PlanRun(const Experiment& experiment) {
    const rig::RigLimits limits = rig::RigLimits::Sistr();
    const double period_s = 1.0 / experiment.rig.controller.rate_hz;
    PlannedRun run;
    run.obscurants.push_back({0.0, experiment.obscurant});
    if (experiment.kind == ExperimentKind::kRigSweep) {
        // A direct gantry path is already in the world frame: identity mapping, clip as asked.
        rig::WorkspaceMapping identity;
        identity.clip = experiment.mapping.clip;
        const double scan_period_s = sensor::ScanPeriodS(sensor::LmsVariant::FromDegrees(
            experiment.sensor.fov_deg, experiment.sensor.res_deg, true));
        rig::MappedTrajectory mapped = rig::MapToWorkspace(
            BuildSweepTrajectory(experiment.sweep, period_s, scan_period_s, &run.obscurants),
            identity, limits);
        run.setpoints = std::move(mapped.setpoints);
        run.violations = std::move(mapped.violations);
    } else {
        run.aircraft_track = aircraft::Fly(experiment.flight, experiment.flight_options);
        rig::MappedTrajectory mapped =
            rig::MapToWorkspace(run.aircraft_track, experiment.mapping, limits);
        run.setpoints = std::move(mapped.setpoints);
        run.violations = std::move(mapped.violations);
    }
    return run;
}

}  // namespace sistr::experiments
