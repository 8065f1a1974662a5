// The mixed pixels' identifiability statistic (edge_displacement.hpp) on scans cast here, with
// a 2-D slab ray caster of its own: a scanner 2.5 m above a floor with boxes on it, looking down
// across a fan of +-60 deg. A scale error of the beam angles, a footprint, a constant angle offset
// and a range bias each change the readings as their physics says; the tally must tell the
// first, whose edge beams misread toward the fan's end they are on (A = sign(eps) exactly, every
// misread is a line of sight moved past an edge), from the others (A = 0 by symmetry). The
// thresholds are the built-in model's (nominal.yaml, diagnose.identify), as the gate uses them.
#include "sistr/diagnose/edge_displacement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "sistr/diagnose/nominal_model.hpp"

namespace sistr::diagnose {
namespace {

constexpr double kHeightM = 2.5;
constexpr double kNoiseSdM = 0.0111;  // the nominal range sd
constexpr double kDeg = M_PI / 180.0;

struct Box {
    double x0, x1, height;
};

// Range along the ray at angle theta from the nadir (positive toward +x), to the floor or the
// nearest box: the slab method on x in [x0, x1], z in [0, height].
double CastRange(double theta, const std::vector<Box>& boxes) {
    const double dx = std::sin(theta), dz = -std::cos(theta);
    double best = kHeightM / -dz;
    for (const Box& b : boxes) {
        double t_lo = 0.0, t_hi = std::numeric_limits<double>::infinity();
        auto slab = [&](double origin, double dir, double lo, double hi) {
            if (std::abs(dir) < 1e-12) {
                if (origin < lo || origin > hi) t_hi = -1.0;
                return;
            }
            double a = (lo - origin) / dir, c = (hi - origin) / dir;
            if (a > c) std::swap(a, c);
            t_lo = std::max(t_lo, a);
            t_hi = std::min(t_hi, c);
        };
        slab(0.0, dx, b.x0, b.x1);
        slab(kHeightM, dz, 0.0, b.height);
        if (t_lo <= t_hi && t_lo > 0.0) best = std::min(best, t_lo);
    }
    return best;
}

// Boxes 0.4-0.8 m wide and 0.3-1.0 m tall over x in -3..3 m, the whole layout moved by up to a
// metre so that the edges fall anywhere between beams; `mirrored` adds each box's mirror image
// about the nadir (a scene symmetric across the scan).
std::vector<Box> Scene(std::mt19937_64& rng, bool mirrored) {
    std::uniform_real_distribution<double> shift(0.0, 1.0), width(0.4, 0.8), height(0.3, 1.0);
    const double u = shift(rng);
    std::vector<Box> boxes;
    for (double x = -3.0; x < 2.5; x += 1.4) {
        const double w = width(rng);
        boxes.push_back({x + u, x + u + w, height(rng)});
    }
    if (mirrored) {
        const std::size_t n = boxes.size();
        for (std::size_t i = 0; i < n; ++i)
            boxes.push_back({-boxes[i].x1, -boxes[i].x0, boxes[i].height});
    }
    return boxes;
}

// The fan: beams every 0.5 deg over +-60 deg, offsets from the middle in degrees.
std::vector<double> FanDeg() {
    std::vector<double> out;
    for (int i = -120; i <= 120; ++i) out.push_back(0.5 * i);
    return out;
}

// `scans` scenes; the model is the thin beam at the nominal angle, the reading what `read`
// returns for that beam (its nominal angle in rad and the scene) plus the nominal noise.
EdgeDisplacement Tally(int scans, bool mirrored,
                       const std::function<double(double, const std::vector<Box>&)>& read) {
    const NominalModel& nominal = BuiltInNominalModel();
    EdgeDisplacementTally tally(nominal.identify.edge_step_m,
                                nominal.mixed_pixels.between_margin_sd * kNoiseSdM);
    const std::vector<double> fan = FanDeg();
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, kNoiseSdM);
    std::vector<float> model_m(fan.size()), residual_m(fan.size());
    for (int k = 0; k < scans; ++k) {
        const std::vector<Box> boxes = Scene(rng, mirrored);
        for (std::size_t b = 0; b < fan.size(); ++b) {
            const double model = CastRange(fan[b] * kDeg, boxes);
            model_m[b] = static_cast<float>(model);
            residual_m[b] = static_cast<float>(read(fan[b] * kDeg, boxes) + noise(rng) - model);
        }
        tally.AddScan(model_m, residual_m, fan);
    }
    return tally.Result();
}

// Is it named? The gate's decision with the built-in thresholds.
bool LooksLikeAFootprint(const EdgeDisplacement& d) {
    const NominalModel::Identify& id = BuiltInNominalModel().identify;
    return !d.OneWay(id.mixed_max_edge_asymmetry, id.mixed_edge_asymmetry_sigmas);
}

auto AngleScale(double epsilon) {
    return [epsilon](double theta, const std::vector<Box>& boxes) {
        return CastRange((1.0 + epsilon) * theta, boxes);
    };
}

// A uniform disc seen edge-on: the mean range of nine rays evenly across the divergence.
auto Footprint(double divergence_rad) {
    return [divergence_rad](double theta, const std::vector<Box>& boxes) {
        double sum = 0.0;
        for (int k = 0; k < 9; ++k)
            sum += CastRange(theta + divergence_rad * (k / 8.0 - 0.5), boxes);
        return sum / 9.0;
    };
}

TEST(DiagnoseEdgeDisplacement, AStretchedFanMisreadsEveryEdgeTowardTheFansEnds) {
    // eps = +0.01: up to 0.6 deg at the fan's ends, more than a beam's spacing.
    const EdgeDisplacement d = Tally(200, false, AngleScale(0.01));
    EXPECT_GT(d.misread, 200);
    EXPECT_NEAR(d.asymmetry, 1.0, 0.02);
    EXPECT_GT(d.sigmas, 10.0);
    EXPECT_FALSE(LooksLikeAFootprint(d));
}

TEST(DiagnoseEdgeDisplacement, AShrunkFanMisreadsEveryEdgeTowardTheMiddle) {
    const EdgeDisplacement d = Tally(200, false, AngleScale(-0.01));
    EXPECT_GT(d.misread, 200);
    EXPECT_NEAR(d.asymmetry, -1.0, 0.02);
    EXPECT_LT(d.sigmas, -10.0);
    EXPECT_FALSE(LooksLikeAFootprint(d));
}

TEST(DiagnoseEdgeDisplacement, AFootprintPullsBothSidesOfAnEdgeAlike) {
    // 20 mrad, over two beam spacings: both beams beside an edge read between its surfaces.
    const EdgeDisplacement d = Tally(200, false, Footprint(0.02));
    EXPECT_GT(d.misread, 200);
    EXPECT_NEAR(d.asymmetry, 0.0, 0.15);
    EXPECT_TRUE(LooksLikeAFootprint(d));
}

TEST(DiagnoseEdgeDisplacement, AConstantAngleOffsetMovesEdgesOneWayOnBothSidesOfTheScan) {
    // A mount yaw of 0.4 deg: every line of sight moves the same way, so over a scene symmetric
    // across the scan the outward and inward misreads cancel.
    const EdgeDisplacement d = Tally(200, true, [](double theta, const std::vector<Box>& boxes) {
        return CastRange(theta + 0.4 * kDeg, boxes);
    });
    EXPECT_GT(d.misread, 200);
    EXPECT_NEAR(d.asymmetry, 0.0, 0.1);
    EXPECT_TRUE(LooksLikeAFootprint(d));
}

TEST(DiagnoseEdgeDisplacement, ARangeBiasOnEveryBeamDisplacesNoEdge) {
    // 45 mm, 4 sd of the noise: without the scan's median taken off, half the edge beams (some
    // thousands) would read toward their far neighbour, and the far surfaces here lie outward of
    // the boxes (A = 1). With it, only the noise's own tail beyond 4 sd is left: 6.3e-5 of the
    // 48,200 beams, 3 expected, more than 11 with a chance under 1e-4.
    const EdgeDisplacement d = Tally(200, false, [](double theta, const std::vector<Box>& boxes) {
        return CastRange(theta, boxes) + 0.045;
    });
    EXPECT_LE(d.misread, 11);
    EXPECT_TRUE(LooksLikeAFootprint(d));
}

TEST(DiagnoseEdgeDisplacement, OneWayNeedsAnAsymmetryBothLargeAndSignificant) {
    // Two misreads toward the fan's end: A = 1 but 1.4 sd, chance; 400 at A = 0.3: 6 sd, but a
    // footprint's pull is nowhere near that even (the catalogue's two footprints: 0.21, -0.18).
    EXPECT_FALSE((EdgeDisplacement{2, 1.0, std::sqrt(2.0)}.OneWay(0.5, 4.0)));
    EXPECT_FALSE((EdgeDisplacement{400, 0.3, 6.0}.OneWay(0.5, 4.0)));
    EXPECT_TRUE((EdgeDisplacement{400, -0.6, -12.0}.OneWay(0.5, 4.0)));
}

TEST(DiagnoseEdgeDisplacement, CountsAReadingOnlyTowardANeighbourItDoesNotOvershoot) {
    const NominalModel& nominal = BuiltInNominalModel();
    EdgeDisplacementTally tally(nominal.identify.edge_step_m, 0.044);
    // A step from 2.0 to 2.5 m between beams 1 and 2; the other beams read the model.
    const std::vector<float> model{2.0f, 2.0f, 2.5f, 2.5f, 2.5f, 2.5f};
    const std::vector<double> offset_deg{-2.0, -1.0, 1.0, 2.0, 3.0, 4.0};
    // Beam 1 (1 deg inward of the middle) reads 0.9 m long: past the far surface, an outlier.
    tally.AddScan(model, std::vector<float>{0, 0.9f, 0, 0, 0, 0}, offset_deg);
    EXPECT_EQ(tally.Result().misread, 0);
    // Beam 1 reads the far surface: toward the next beam, d = +1 at w = -1 deg.
    tally.AddScan(model, std::vector<float>{0, 0.5f, 0, 0, 0, 0}, offset_deg);
    // Beam 3 reads 0.3 m short: no neighbour's surface lies that way.
    tally.AddScan(model, std::vector<float>{0, 0, 0, -0.3f, 0, 0}, offset_deg);
    const EdgeDisplacement d = tally.Result();
    EXPECT_EQ(d.misread, 1);
    EXPECT_DOUBLE_EQ(d.asymmetry, -1.0);
    EXPECT_DOUBLE_EQ(d.sigmas, -1.0);
}

}  // namespace
}  // namespace sistr::diagnose
