#pragma once
// What an experiment will make the rig do, worked out before anything moves: the setpoints in
// the world frame, every place they had to be clipped or cannot be flown, and, for a flight,
// the aircraft's own track.
#include <vector>

#include "sistr/core/trajectory.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::experiments {

// The obscurant from t_s on (until the next change).
struct ObscurantChange {
    double t_s = 0.0;
    ObscurantConfig obscurant;
};

struct PlannedRun {
    Trajectory setpoints;                         // world frame, from t = 0
    std::vector<rig::LimitViolation> violations;  // clipped or not flyable
    Trajectory aircraft_track;                    // flights only: local frame of the aircraft
    std::vector<ObscurantChange> obscurants;      // the first at t = 0: the experiment's own

    bool Flyable() const;
};

// Builds the sweep path or flies the aircraft model, maps and checks. Nothing moves.
PlannedRun PlanRun(const Experiment& experiment);

// The sweep's steps as one trajectory sampled every period_s (straight moves at each
// waypoint's speed, holds; a scans step holds for that many scans of scan_period_s), and the
// times at which its obscurant steps take effect (appended to `obscurants`, may be null).
Trajectory BuildSweepTrajectory(const SweepPath& path, double period_s, double scan_period_s = 0.0,
                                std::vector<ObscurantChange>* obscurants = nullptr);

}  // namespace sistr::experiments
