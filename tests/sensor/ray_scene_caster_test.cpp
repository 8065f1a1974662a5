#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "sistr/core/pose.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/recording/sensor_info.hpp"
#include "sistr/sensor/material_table.hpp"
#include "sistr/sensor/scene_caster.hpp"

namespace sistr::sensor {
namespace {

using Eigen::Vector3d;

recording::Scene MockUrbanScene() {
    return recording::ReadScene(std::filesystem::path(SISTR_SOURCE_DIR) /
                                "experiments/scenes/sistr_mock_urban.json");
}

// Level rays along +x from the origin through foliage x in [1, 1 + length] (no floor in reach).
std::vector<double> FoliageRanges(double length_m, double hit_per_m, int rays, std::uint64_t seed) {
    recording::Scene scene;
    scene.floor_z = -10.0;
    scene.foliage.push_back({{1.0, -1.0, -1.0}, {1.0 + length_m, 1.0, 1.0}, hit_per_m});
    const SceneCaster caster(scene);
    std::mt19937_64 rng(seed);
    std::vector<double> ranges;
    for (int i = 0; i < rays; ++i) {
        ranges.push_back(caster.Cast(Vector3d::Zero(), Vector3d::UnitX(), 1e3, rng).range_m);
    }
    return ranges;
}

TEST(SceneCaster, MeanFirstHitDepthInThickFoliageIsOneOverTheRate) {
    const double rate = 2.0;
    const int n = 20000;
    double sum = 0.0;
    for (const double r : FoliageRanges(100.0, rate, n, 11)) sum += r - 1.0;
    // Exp(rate): mean 1 / rate, standard error (1 / rate) / sqrt(n).
    EXPECT_NEAR(sum / n, 1.0 / rate, 4.0 * (1.0 / rate) / std::sqrt(n));
}

TEST(SceneCaster, FractionOfBeamsPassingThroughFoliageIsExpOfMinusRateTimesLength) {
    const double rate = 2.0;
    const double length = 0.5;
    const int n = 20000;
    int passed = 0;
    for (const double r : FoliageRanges(length, rate, n, 12)) passed += (r == kNoHit);
    const double p = std::exp(-rate * length);
    EXPECT_NEAR(static_cast<double>(passed) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
}

TEST(SceneCaster, FoliageHitsAreReportedWithFoliageReflectivityAndHidePrimitivesBehind) {
    recording::Scene scene;
    scene.floor_z = -10.0;
    scene.foliage.push_back({{1.0, -1.0, -1.0}, {3.0, 1.0, 1.0}, 1e6});  // dense: hit at entry
    scene.boxes.push_back({{4.0, -1.0, -1.0}, {5.0, 1.0, 1.0}, "white_paper"});
    const SceneCaster caster(scene);
    std::mt19937_64 rng(3);
    const SurfaceHit hit = caster.Cast(Vector3d::Zero(), Vector3d::UnitX(), 8.0, rng);
    EXPECT_NEAR(hit.range_m, 1.0, 1e-4);
    EXPECT_EQ(hit.reflectivity, kFoliageReflectivity);
    const SurfaceHit sideways = caster.Cast({0, 0, 2}, Vector3d::UnitX(), 8.0, rng);
    EXPECT_EQ(sideways.range_m, kNoHit);  // above both
}

TEST(SceneCaster, ReportsTheMaterialReflectivityAndNothingBeyondMaxRange) {
    recording::Scene scene;
    scene.floor_z = 0.0;
    scene.boxes.push_back({{3.0, -1.0, 0.0}, {3.1, 1.0, 2.0}, "brick"});
    const SceneCaster caster(scene);
    std::mt19937_64 rng(1);
    const SurfaceHit wall = caster.Cast({0, 0, 1}, Vector3d::UnitX(), 8.0, rng);
    EXPECT_DOUBLE_EQ(wall.range_m, 3.0);
    EXPECT_DOUBLE_EQ(wall.reflectivity, 0.30);
    EXPECT_EQ(caster.Cast({0, 0, 1}, Vector3d::UnitX(), 2.9, rng).range_m, kNoHit);
    const SurfaceHit floor = caster.Cast({0, 0, 1}, -Vector3d::UnitZ(), 8.0, rng);
    EXPECT_DOUBLE_EQ(floor.range_m, 1.0);
    EXPECT_DOUBLE_EQ(floor.reflectivity, kFloorReflectivity);
}

// The fan culling must never drop a beam: over the mock urban scene (foliage removed, so that
// no draws differ) and random carriage poses, CastFan equals Cast beam by beam, exactly.
TEST(SceneCaster, FanCastEqualsBeamByBeamCastOnTheMockUrbanScene) {
    recording::Scene scene = MockUrbanScene();
    scene.foliage.clear();
    const SceneCaster caster(scene);
    for (const double res_deg : {0.5, 0.25}) {
        recording::SensorInfo sensor;
        sensor.res_deg = res_deg;
        sensor.fov_deg = res_deg == 0.25 ? 100.0 : 180.0;
        std::mt19937_64 pose_rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::mt19937_64 rng(1);
        int hits_seen = 0;
        for (int scan = 0; scan < 300; ++scan) {
            const Pose carriage = Pose::FromXyzRpy(
                5.79 * u(pose_rng), 5.49 * u(pose_rng), 0.5 + 2.0 * u(pose_rng),
                0.6 * (u(pose_rng) - 0.5), 0.6 * (u(pose_rng) - 0.5), 6.28 * u(pose_rng));
            const Eigen::Isometry3d T_ws = carriage.Transform() * sensor.mount.Transform();
            std::vector<Vector3d> dirs;
            for (int i = 0; i < sensor.BeamCount(); ++i) {
                dirs.push_back(T_ws.linear() * sensor.BeamDirection(i));
            }
            const BeamFan fan{T_ws.translation(), T_ws.linear(),
                              sensor.BeamAngleDeg(0) * M_PI / 180.0, res_deg * M_PI / 180.0, dirs};
            std::vector<SurfaceHit> hits(dirs.size());
            caster.CastFan(fan, 8.0, rng, hits);
            for (std::size_t i = 0; i < dirs.size(); ++i) {
                const SurfaceHit one = caster.Cast(fan.origin_w, dirs[i], 8.0, rng);
                ASSERT_EQ(hits[i].range_m, one.range_m) << "scan " << scan << " beam " << i;
                ASSERT_EQ(hits[i].reflectivity, one.reflectivity);
                hits_seen += (one.range_m != kNoHit && one.reflectivity != kFloorReflectivity);
            }
        }
        EXPECT_GT(hits_seen, 1000);  // the poses do see objects, not only the floor
    }
}

// A footprint's off-centre rays (diagnose's mixed pixels): each beam's ray turned by up to the
// fan's spread, off the scan plane too. The widened culling must still never drop one.
TEST(SceneCaster, FanCastOfRaysWithinASpreadOfTheBeamsEqualsCast) {
    recording::Scene scene = MockUrbanScene();
    scene.foliage.clear();
    const SceneCaster caster(scene);
    recording::SensorInfo sensor;
    std::mt19937_64 pose_rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::mt19937_64 rng(1);
    for (const double spread : {0.002, 0.03}) {
        int hits_seen = 0, differ_from_centre = 0;
        for (int scan = 0; scan < 200; ++scan) {
            const Pose carriage = Pose::FromXyzRpy(
                5.79 * u(pose_rng), 5.49 * u(pose_rng), 0.5 + 2.0 * u(pose_rng),
                0.6 * (u(pose_rng) - 0.5), 0.6 * (u(pose_rng) - 0.5), 6.28 * u(pose_rng));
            const Eigen::Isometry3d T_ws = carriage.Transform() * sensor.mount.Transform();
            std::vector<Vector3d> centres, dirs;
            for (int i = 0; i < sensor.BeamCount(); ++i) {
                const Vector3d d = sensor.BeamDirection(i);
                // Turned by the full spread about a random axis normal to the beam.
                const Vector3d axis =
                    d.cross(Vector3d(u(pose_rng) - 0.5, u(pose_rng) - 0.5, u(pose_rng) - 0.5))
                        .normalized();
                centres.push_back(T_ws.linear() * d);
                dirs.push_back(T_ws.linear() * (Eigen::AngleAxisd(spread, axis) * d));
            }
            const double first = sensor.BeamAngleDeg(0) * M_PI / 180.0,
                         step = sensor.res_deg * M_PI / 180.0;
            std::vector<SurfaceHit> hits(dirs.size()), centre_hits(dirs.size());
            caster.CastFan(BeamFan{T_ws.translation(), T_ws.linear(), first, step, dirs, spread},
                           8.0, rng, hits);
            caster.CastFan(BeamFan{T_ws.translation(), T_ws.linear(), first, step, centres}, 8.0,
                           rng, centre_hits);
            for (std::size_t i = 0; i < dirs.size(); ++i) {
                const SurfaceHit one = caster.Cast(T_ws.translation(), dirs[i], 8.0, rng);
                ASSERT_EQ(hits[i].range_m, one.range_m)
                    << "spread " << spread << " scan " << scan << " beam " << i;
                ASSERT_EQ(hits[i].reflectivity, one.reflectivity);
                hits_seen += (one.range_m != kNoHit && one.reflectivity != kFloorReflectivity);
                differ_from_centre += (one.reflectivity != centre_hits[i].reflectivity);
            }
        }
        EXPECT_GT(hits_seen, 1000);
        EXPECT_GT(differ_from_centre, 10)
            << spread;  // the turned rays do cross edges the beams do not
    }
}

// The first solid along a ray by testing every primitive of the scene, no culling at all.
SurfaceHit EveryPrimitiveFirstHit(const recording::Scene& scene, const Vector3d& o,
                                  const Vector3d& d, double max_range_m) {
    SurfaceHit best{RayFloor(o, d, scene.floor_z), kFloorReflectivity};
    const auto consider = [&](const RayInterval& iv, double reflectivity) {
        const double t = FirstCrossing(iv);
        if (t < best.range_m) best = {t, reflectivity};
    };
    for (const recording::SceneBox& b : scene.boxes) {
        consider(RayBox(o, d, d.cwiseInverse(), b.min, b.max), MaterialReflectivity(b.material));
    }
    for (const recording::SceneCylinder& c : scene.cylinders) {
        consider(RayVerticalCylinder(o, d, c.base.x(), c.base.y(), c.radius, c.base.z(),
                                     c.base.z() + c.height),
                 MaterialReflectivity(c.material));
    }
    for (const recording::SceneWire& w : scene.wires) {
        const double length = (w.b - w.a).norm();
        consider(RayCapsule(o, d, w.a, (w.b - w.a) / length, length, w.radius), kWireReflectivity);
    }
    if (best.range_m > max_range_m) best = {};
    return best;
}

// Diagnose's mixed pixels under pose noise: rays from within a radius of one origin, within an
// angle of one direction. Among the bundle's candidates every ray must find what a test of every
// primitive finds, while the candidates are few (or the culling is not culling).
TEST(SceneCaster, CastAmongABundlesCandidatesEqualsTestingEveryPrimitive) {
    recording::Scene scene = MockUrbanScene();
    scene.foliage.clear();
    const SceneCaster caster(scene);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto random_unit = [&] {
        Vector3d v;
        do v = Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
        while (v.norm() > 1.0 || v.norm() < 0.1);
        return Vector3d(v.normalized());
    };
    std::size_t candidates = 0, bundles = 0;
    int objects_seen = 0, misses_seen = 0;
    std::vector<std::uint32_t> among;  // refilled by each bundle, as a diagnosis does
    for (const double radius : {0.0, 0.003, 0.05}) {
        for (const double angle : {0.0, 0.012, 0.06}) {
            for (int n = 0; n < 400; ++n) {
                // From 0.3 to 2.5 m up, looking anywhere but mostly down, as a rig's scanner does.
                Vector3d axis = random_unit();
                if (n % 4 != 0) axis.z() = -std::abs(axis.z());
                const RayBundle bundle{Vector3d(5.79 * u(rng), 5.49 * u(rng), 0.3 + 2.2 * u(rng)),
                                       axis, radius, angle};
                caster.BundleCandidates(bundle, 8.0, among);
                candidates += among.size();
                ++bundles;
                for (int r = 0; r < 20; ++r) {
                    // The bundle's edges most of all: the full radius and the full angle.
                    const Vector3d o =
                        bundle.origin_w + radius * (r % 2 ? 1.0 : u(rng)) * random_unit();
                    const Vector3d turn_axis = axis.cross(random_unit()).normalized();
                    const Vector3d d =
                        Eigen::AngleAxisd(angle * (r % 3 ? 1.0 : u(rng)), turn_axis) * axis;
                    const SurfaceHit expected = EveryPrimitiveFirstHit(scene, o, d, 8.0);
                    const SurfaceHit among_hit = caster.CastAmong(among, o, d, 8.0, rng);
                    const SurfaceHit all_hit = caster.Cast(o, d, 8.0, rng);
                    ASSERT_EQ(among_hit.range_m, expected.range_m)
                        << radius << " " << angle << " " << n << " " << r;
                    ASSERT_EQ(among_hit.reflectivity, expected.reflectivity);
                    ASSERT_EQ(all_hit.range_m, expected.range_m);
                    ASSERT_EQ(all_hit.reflectivity, expected.reflectivity);
                    objects_seen +=
                        expected.range_m != kNoHit && expected.reflectivity != kFloorReflectivity;
                    misses_seen += expected.range_m == kNoHit;
                }
            }
        }
    }
    EXPECT_GT(objects_seen, 3000);
    EXPECT_GT(misses_seen, 100);  // upward rays: the range limit, no floor to bound the reach
    const double mean = static_cast<double>(candidates) / static_cast<double>(bundles);
    EXPECT_LT(mean, 0.25 * static_cast<double>(caster.PrimitiveCount())) << mean;
}

TEST(SceneCaster, EveryMockUrbanObjectIsInsideTheEnclosureAndBelowAScannerTwoMetresUp) {
    const recording::Scene scene = MockUrbanScene();
    const Vector3d lo(0.0, 0.0, 0.0);
    const Vector3d hi(5.79, 5.49, 2.0);
    const auto inside = [&](const Vector3d& p) {
        return (p.array() >= lo.array() - 1e-12).all() && (p.array() <= hi.array() + 1e-12).all();
    };
    int walls = 0;
    for (const recording::SceneBox& b : scene.boxes) {
        if (b.max.z() > 6.0) {  // an enclosure wall: outside the floor area, full height
            ++walls;
            EXPECT_TRUE(b.max.x() <= 0.0 || b.min.x() >= 5.79 || b.max.y() <= 0.0 ||
                        b.min.y() >= 5.49);
            continue;
        }
        EXPECT_TRUE(inside(b.min) && inside(b.max)) << b.material;
        EXPECT_TRUE(IsKnownMaterial(b.material)) << b.material;
    }
    EXPECT_EQ(walls, 4);
    for (const recording::SceneCylinder& c : scene.cylinders) {
        EXPECT_TRUE(inside(c.base) && inside(c.base + Vector3d(0, 0, c.height)));
        EXPECT_TRUE(IsKnownMaterial(c.material)) << c.material;
    }
    for (const recording::SceneWire& w : scene.wires) {
        EXPECT_TRUE(inside(w.a) && inside(w.b));
        EXPECT_DOUBLE_EQ(w.radius, 0.003);  // 6 mm wires (seed paper)
    }
    for (const recording::SceneFoliage& f : scene.foliage)
        EXPECT_TRUE(inside(f.min) && inside(f.max));
}

}  // namespace
}  // namespace sistr::sensor
