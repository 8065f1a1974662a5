// The map's yardsticks: distance to the scene's surfaces and the relation metric of Kuemmerle
// et al. 2009, against hand-computed values.
#include "sistr/mapping/mapping_evaluation.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace sistr::mapping {
namespace {

TEST(MappingEvaluation, DistanceToSceneIsToTheNearestSurface) {
    recording::Scene scene;
    scene.boxes.push_back({{1, 1, 0}, {2, 2, 1}, "plywood"});
    scene.cylinders.push_back({{5, 5, 0}, 0.1, 2.0, "steel"});
    scene.wires.push_back({{0, 4, 3}, {2, 4, 3}, 0.003});
    EXPECT_NEAR(DistanceToScene(scene, {0.5, 0.5, 0.2}), 0.2, 1e-12);    // the floor
    EXPECT_NEAR(DistanceToScene(scene, {1.5, 1.5, 1.05}), 0.05, 1e-12);  // above the box top
    EXPECT_NEAR(DistanceToScene(scene, {1.5, 1.5, 0.9}), 0.1, 1e-12);  // inside, 0.1 below the top
    EXPECT_NEAR(DistanceToScene(scene, {5.3, 5.0, 1.0}), 0.2, 1e-12);  // beside the cylinder
    EXPECT_NEAR(DistanceToScene(scene, {1.0, 4.0, 3.1}), 0.097, 1e-12);  // over the wire
}

TEST(MappingEvaluation, RelationErrorIsTheMotionDifference) {
    const std::vector<double> t = {0.0, 1.0, 2.0};
    const std::vector<Pose> reference = {Pose::FromXyzRpy(0, 0, 0, 0, 0, 0),
                                         Pose::FromXyzRpy(1, 0, 0, 0, 0, 0),
                                         Pose::FromXyzRpy(2, 0, 0, 0, 0, 0)};
    // The estimate is 0.1 m long on the second step and turned 2 deg there.
    const double turn = 2.0 * std::numbers::pi / 180.0;
    const std::vector<Pose> estimate = {reference[0], reference[1],
                                        Pose::FromXyzRpy(2.1, 0, 0, 0, 0, turn)};
    const auto relations = RelationsFromPoses(t, reference, 0.0);
    ASSERT_EQ(relations.size(), 2u);
    const RelationError e = EvaluateRelations(relations, t, estimate);
    EXPECT_NEAR(e.abs_trans_mean_m, 0.05, 1e-12);
    EXPECT_NEAR(e.abs_trans_sd_m, std::sqrt(0.005), 1e-12);  // sample sd of {0, 0.1}
    EXPECT_NEAR(e.abs_rot_mean_deg, 1.0, 1e-9);
    EXPECT_NEAR(e.sq_rot_mean_deg2, 2.0, 1e-9);
    EXPECT_EQ(RelationsFromPoses(t, reference, 1.5).size(), 2u);
    EXPECT_EQ(RelationsFromPoses(t, reference, 2.0).size(), 3u);
}

TEST(MappingEvaluation, ComparePosesReportsPerAxisRms) {
    const std::vector<Pose> reference = {Pose{}, Pose{}};
    const std::vector<Pose> estimate = {Pose::FromXyzRpy(0.03, 0, 0, 0, 0, 0),
                                        Pose::FromXyzRpy(-0.03, 0, 0.04, 0, 0, 0)};
    const PoseError e = ComparePoses(estimate, reference);
    EXPECT_NEAR(e.rms_xyz_m[0], 0.03, 1e-12);
    EXPECT_NEAR(e.rms_xyz_m[2], std::sqrt(0.0008), 1e-12);
    EXPECT_NEAR(e.rms_translation_m, std::sqrt((0.0009 + 0.0025) / 2), 1e-12);
}

}  // namespace
}  // namespace sistr::mapping
