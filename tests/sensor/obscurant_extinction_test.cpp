#include <gtest/gtest.h>

#include <memory>

#include "sistr/sensor/extinction.hpp"
#include "sistr/sensor/extinction_profile.hpp"
#include "sistr/sensor/obscurant_uniform.hpp"

namespace sistr::sensor {
namespace {

TEST(ObscurantExtinction, TwoPercentKoschmiederIsThreePointNineOneTwoOverVisibility) {
    for (const double v_m : {5.0, 15.0, 50.0, 500.0}) {
        EXPECT_NEAR(ExtinctionFromMor(v_m), 3.912 / v_m, 1e-4 * 3.912 / v_m) << v_m;
        EXPECT_NEAR(MorFromExtinction(ExtinctionFromMor(v_m)), v_m, 1e-9 * v_m);
    }
}

TEST(ObscurantExtinction, FivePercentConventionIsTwoPointNineNineSixOverVisibility) {
    for (const double v_m : {5.0, 15.0, 50.0}) {
        EXPECT_NEAR(ExtinctionFromVisibility5Percent(v_m), 2.996 / v_m, 1e-4 * 2.996 / v_m);
    }
}

TEST(ObscurantExtinction, UniformObscurantFillsOnlyItsBox) {
    const UniformObscurant box(10.0, ObscurantBox{{1, -1, -1}, {2, 1, 1}});
    EXPECT_NEAR(box.ExtinctionPerM({1.5, 0, 0}, 0.0), 3.912 / 10.0, 1e-4);
    EXPECT_EQ(box.ExtinctionPerM({2.5, 0, 0}, 0.0), 0.0);
    EXPECT_EQ(box.ExtinctionPerM({1.5, 2, 0}, 0.0), 0.0);
    const UniformObscurant everywhere(10.0);
    EXPECT_NEAR(everywhere.ExtinctionPerM({100, -50, 3}, 7.0), 3.912 / 10.0, 1e-4);
}

// Two slabs along x: [1, 2] m at V = 10 m and [2.5, 4] m at V = 5 m.
class TwoSlabs final : public ObscurantField {
  public:
    double ExtinctionPerM(const Eigen::Vector3d& p_w, double t_s) const override {
        return near_.ExtinctionPerM(p_w, t_s) + far_.ExtinctionPerM(p_w, t_s);
    }

  private:
    UniformObscurant near_{10.0, ObscurantBox{{1, -1, -1}, {2, 1, 1}}};
    UniformObscurant far_{5.0, ObscurantBox{{2.5, -1, -1}, {4, 1, 1}}};
};

TEST(ObscurantExtinction, OpticalDepthOfPiecewiseUniformFieldMatchesItsAnalyticIntegral) {
    const TwoSlabs field;
    const ExtinctionProfile profile = SampleExtinction(field, BeamRay{}, 6.0, 0.01);
    const double a_near = ExtinctionFromMor(10.0), a_far = ExtinctionFromMor(5.0);
    // One cell (0.01 m) of the densest slab bounds the midpoint rule's error at an edge.
    const double tolerance = a_far * 0.01;
    EXPECT_NEAR(profile.OpticalDepth(0.5), 0.0, 1e-12);
    EXPECT_NEAR(profile.OpticalDepth(1.5), 0.5 * a_near, tolerance);
    EXPECT_NEAR(profile.OpticalDepth(2.25), a_near, tolerance);
    EXPECT_NEAR(profile.OpticalDepth(3.0), a_near + 0.5 * a_far, tolerance);
    EXPECT_NEAR(profile.OpticalDepth(6.0), a_near + 1.5 * a_far, tolerance);
}

TEST(ObscurantExtinction, SamplingStopsOnceTheBeamIsOpaque) {
    const UniformObscurant thick(0.5);  // alpha = 7.8 / m
    const ExtinctionProfile profile = SampleExtinction(thick, BeamRay{}, 50.0, 0.01, 15.0);
    // tau = 15 is reached at 15 / 7.824 = 1.917 m.
    EXPECT_NEAR(profile.LengthM(), 15.0 / ExtinctionFromMor(0.5), 0.02);
}

}  // namespace
}  // namespace sistr::sensor
