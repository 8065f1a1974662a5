// The consistent map's links (MappingLinks::kConsistent, scan_links.cpp): a return to an area is
// linked and closes the loop the odometry left open; a run without a return, and a return to a
// place that changed, are mapped with a warning naming what happened, never a crash.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

#include "planar_walls.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {
namespace {

// A hall with a few pillars, so that every stretch of it has corners to align on.
std::vector<Segment> Hall(double shift_m = 0.0) {
    std::vector<Segment> walls = {
        {{-2, -3}, {14, -3}}, {{14, -3}, {14, 3}}, {{14, 3}, {-2, 3}}, {{-2, 3}, {-2, -3}}};
    for (double x : {2.0, 5.5, 9.0, 12.0}) {
        const double y = (x == 5.5 ? 1.2 : -1.0) + shift_m;
        walls.push_back({{x, y}, {x + 0.6, y}});
        walls.push_back({{x + 0.6, y}, {x + 0.6, y + 0.6}});
        walls.push_back({{x + 0.6, y + 0.6}, {x, y + 0.6}});
        walls.push_back({{x, y + 0.6}, {x, y}});
    }
    return walls;
}

struct TrialRun {
    MappingInput input;
    std::vector<Eigen::Vector3d> truth;  // x, y, yaw
};

// Out along the hall, back, and out again (the second lap through `return_hall`), 0.5 s a
// scan, odometry whose yaw drifts by `yaw_drift_rad` a step: the second lap sees what the first
// saw, tens of seconds later.
TrialRun OutAndBack(int scans_each_way, double yaw_drift_rad, const std::vector<Segment>& hall,
                    const std::vector<Segment>& return_hall) {
    std::mt19937_64 rng(5);
    TrialRun run;
    run.input.mount = Pose::FromXyzRpy(0, 0, 0, 0, 0, 0);
    for (int s = 0; s < 3 * scans_each_way; ++s) {
        const int leg = s / scans_each_way, i = s % scans_each_way;
        const int k = leg == 1 ? scans_each_way - 1 - i : i;
        run.truth.emplace_back(0.25 * k, 0.2 * std::sin(0.3 * k),
                               leg == 1 ? std::numbers::pi : 0.0);
    }
    Eigen::Vector3d measured = run.truth.front();
    for (std::size_t s = 0; s < run.truth.size(); ++s) {
        if (s > 0) {
            // The true step in the previous pose's frame, turned by the drift so far.
            const Eigen::Vector3d& a = run.truth[s - 1];
            const Eigen::Vector3d& b = run.truth[s];
            const Eigen::Vector2d step = Eigen::Rotation2Dd(-a.z()) * (b - a).head<2>();
            const double yaw = measured.z() + (b.z() - a.z()) + yaw_drift_rad;
            measured.head<2>() += Eigen::Rotation2Dd(measured.z()) * step;
            measured.z() = yaw;
        }
        run.input.t.push_back(0.5 * static_cast<double>(s));
        run.input.measured.push_back(
            Pose::FromXyzRpy(measured.x(), measured.y(), 0, 0, 0, measured.z()));
        const bool second_lap = s >= 2 * run.truth.size() / 3;
        run.input.points_s.push_back(
            Scan(second_lap ? return_hall : hall, run.truth[s], rng, 0.01));
    }
    return run;
}

double EndPositionError(const TrialRun& run, const MappingResult& result) {
    // Both relative to the first pose (held without eq. 1).
    const Eigen::Vector3d end = result.poses.back().Translation();
    return (end.head<2>() - run.truth.back().head<2>()).norm();
}

TEST(ScanLinks, AReturnToTheStartClosesTheLoopTheOdometryLeftOpen) {
    const TrialRun run = OutAndBack(40, 0.004, Hall(), Hall());
    MappingConfig consecutive = MappingConfig::PlanarOdometry();
    consecutive.links = MappingLinks::kConsecutive;
    const MappingResult paper = AlignScans(run.input, consecutive);
    const MappingResult consistent = AlignScans(run.input, MappingConfig::PlanarOdometry());
    EXPECT_TRUE(paper.links.empty());
    ASSERT_FALSE(consistent.links.empty());
    std::size_t rejected = 0;
    for (const ScanLink& link : consistent.links) {
        EXPECT_LT(link.a + 1, link.b);
        EXPECT_GE(link.dt_s, 5.0);
        rejected += link.rejected;
    }
    EXPECT_LE(10 * rejected, consistent.links.size());  // nearly all kept
    const double open = EndPositionError(run, paper), closed = EndPositionError(run, consistent);
    std::cout << "end position error: consecutive " << open << " m, consistent " << closed << " m, "
              << consistent.links.size() << " links\n";
    EXPECT_LT(closed, 0.5 * open);
    EXPECT_EQ(consistent.consecutive_pairs, run.input.t.size() - 1);
}

TEST(ScanLinks, ARunWithoutAReturnIsMappedWithAWarning) {
    const TrialRun run = OutAndBack(3, 0.004, Hall(), Hall());  // 4.5 s: nothing 5 s before
    const MappingResult result = AlignScans(run.input, MappingConfig::PlanarOdometry());
    EXPECT_TRUE(result.links.empty());
    bool warned = false;
    for (const std::string& w : result.warnings)
        warned |= w.find("no scan returns to an area") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(ScanLinks, AReturnToAPlaceThatChangedIsRejectedAndNamed) {
    // On the second lap a partition runs along the hall 0.8 m to the left of the path and the
    // pillars stand elsewhere: the first lap's scans and the second's no longer see the same
    // surfaces, so links between the laps find most of their points far from each other. The
    // same laps through an unchanged hall keep every link.
    const MappingConfig config = MappingConfig::PlanarOdometry();
    const auto rejected_links = [](const MappingResult& result) {
        std::size_t rejected = 0;
        for (const ScanLink& link : result.links) rejected += link.rejected;
        return rejected;
    };
    const MappingResult unchanged = AlignScans(OutAndBack(40, 0.0, Hall(), Hall()).input, config);
    ASSERT_FALSE(unchanged.links.empty());
    EXPECT_EQ(rejected_links(unchanged), 0u) << unchanged.links.size() << " links";
    std::vector<Segment> changed = Hall(1.3);
    changed.push_back({{0.5, 0.8}, {12.5, 0.8}});
    const TrialRun run = OutAndBack(40, 0.0, Hall(), changed);
    const MappingResult result = AlignScans(run.input, config);
    std::cout << rejected_links(result) << " of " << result.links.size()
              << " links rejected where the hall changed (" << unchanged.links.size()
              << " through the unchanged hall)\n";
    // Most candidates fail their motion search's fit and are never linked; the rest are rejected.
    EXPECT_LT(result.links.size(), unchanged.links.size());
    ASSERT_GT(rejected_links(result), 0u);
    bool named = false;
    for (const std::string& w : result.warnings)
        named |= w.find("disagree with the solution and were left out: scan ") != std::string::npos;
    EXPECT_TRUE(named);
    for (const Pose& p : result.poses)
        for (double v : p.values) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace sistr::mapping
