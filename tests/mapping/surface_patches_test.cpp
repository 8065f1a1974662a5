// The surface patches (surface_patches.hpp) and their plane term (patch_plane_cost.hpp): the
// four residuals of one scan's share are the sum of its points' squared distances from the
// plane at any pose, a floor on either side of a box is one plane and the box's top another,
// and a surface seen over too short a time gives none.
#include "surface_patches.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "patch_plane_cost.hpp"
#include "sistr/core/pose.hpp"

namespace sistr::mapping {
namespace {

TEST(PatchPlaneCost, FourResidualsAreTheSumOfThePointsSquaredDistancesAtAnyPose) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    // A scan's returns on a surface, in its carriage frame: a line with some spread off it.
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 40; ++i)
        points.push_back({0.3 * g(rng), -0.5 + 0.025 * i + 0.01 * g(rng), -2.0 + 0.05 * g(rng)});
    PatchObservation observation;
    observation.points = static_cast<double>(points.size());
    observation.centroid_c.setZero();
    for (const auto& p : points) observation.centroid_c += p;
    observation.centroid_c /= observation.points;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : points)
        covariance += (p - observation.centroid_c) * (p - observation.centroid_c).transpose();
    covariance /= observation.points;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    for (int k = 0; k < 3; ++k) {
        observation.variances[k] = eigen.eigenvalues()[k];
        observation.axes[k] = eigen.eigenvectors().col(k);
    }
    const double sd = 0.02;
    const PatchPlaneCost cost(observation, sd);
    for (int trial = 0; trial < 20; ++trial) {
        const double pose[6] = {g(rng),       g(rng),       2.0 + 0.1 * g(rng),
                                0.2 * g(rng), 0.2 * g(rng), g(rng)};
        Eigen::Vector3d n(0.1 * g(rng), 0.1 * g(rng), 1.0);
        n.normalize();
        const double d = 0.05 * g(rng);
        double residual[PatchPlaneCost::kResiduals];
        ASSERT_TRUE(cost(pose, n.data(), &d, residual));
        double factored = 0.0;
        for (double r : residual) factored += r * r;
        const Pose p = Pose::FromXyzRpy(pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]);
        double direct = 0.0;
        for (const auto& q : points) {
            const double distance = n.dot(p.Rotation() * q + p.Translation()) - d;
            direct += distance * distance / (sd * sd);
        }
        EXPECT_NEAR(factored, direct, 1e-9 * std::max(1.0, direct)) << "trial " << trial;
    }
}

// A downward scanner 2 m over a floor flown along x for `duration_s`; a box 0.3 m high under
// the middle of the pass. Returns are carriage-frame points, carriage poses level.
struct Pass {
    std::vector<std::vector<Eigen::Vector3d>> points_c;
    std::vector<double> t;
    std::vector<Pose> poses;
};

Pass FloorWithABox(double duration_s, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.005);
    Pass pass;
    const int scans = 300;
    for (int s = 0; s < scans; ++s) {
        const double x = 4.0 * s / (scans - 1);
        pass.t.push_back(duration_s * s / (scans - 1));
        pass.poses.push_back(Pose::FromXyzRpy(x, 0.0, 2.0, 0.0, 0.0, 0.0));
        std::vector<Eigen::Vector3d> points;
        for (int i = 0; i <= 200; ++i) {
            const double y = -2.0 + 0.02 * i;
            const bool on_box = x > 1.5 && x < 2.5 && std::abs(y) < 0.5;
            points.push_back({0.0, y, (on_box ? -1.7 : -2.0) + noise(rng)});
        }
        pass.points_c.push_back(points);
    }
    return pass;
}

TEST(SurfacePatches, AFloorOnEitherSideOfABoxIsOnePlaneAndTheBoxTopAnother) {
    const Pass pass = FloorWithABox(80.0, 3);
    SurfacePatchSettings settings;
    const std::vector<SurfacePatch> patches =
        FindSurfacePatches(pass.points_c, pass.t, pass.poses, settings);
    ASSERT_GE(patches.size(), 2u);
    int floors = 0, tops = 0;
    for (const SurfacePatch& patch : patches) {
        EXPECT_GT(std::abs(patch.normal.z()), 0.999);
        const double height = patch.offset / patch.normal.z();
        EXPECT_LT(patch.rms_m, 0.01);
        if (std::abs(height) < 0.01) {
            ++floors;
            // Scans before and after the box, in one plane.
            bool before = false, after = false;
            for (const PatchObservation& o : patch.observations) {
                before |= pass.poses[o.scan].Translation().x() < 1.4;
                after |= pass.poses[o.scan].Translation().x() > 2.6;
            }
            EXPECT_TRUE(before && after);
        } else {
            EXPECT_NEAR(height, 0.3, 0.01);
            ++tops;
        }
    }
    EXPECT_EQ(floors, 1);
    EXPECT_EQ(tops, 1);
}

TEST(SurfacePatches, VoxelsWhoseReturnsLieOnTwoSurfacesAreSplitNotFitted) {
    const Pass pass = FloorWithABox(80.0, 4);
    SurfacePatchSettings settings;
    settings.merge_angle_rad = 0.0;  // the voxels as found
    for (const SurfacePatch& patch :
         FindSurfacePatches(pass.points_c, pass.t, pass.poses, settings)) {
        // No patch straddles the box's edge: each holds floor or top returns, never both.
        const double height = patch.offset / patch.normal.z();
        EXPECT_TRUE(std::abs(height) < 0.01 || std::abs(height - 0.3) < 0.01) << height;
        EXPECT_LE(patch.size_m, settings.root_m);
    }
}

TEST(SurfacePatches, ASurfaceSeenOverTooShortATimeGivesNone) {
    const Pass pass = FloorWithABox(3.0, 5);  // the whole pass within 3 s
    SurfacePatchSettings settings;
    settings.min_span_s = 5.0;
    EXPECT_TRUE(FindSurfacePatches(pass.points_c, pass.t, pass.poses, settings).empty());
}

}  // namespace
}  // namespace sistr::mapping
