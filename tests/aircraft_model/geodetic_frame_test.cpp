#include "sistr/aircraft_model/geodetic_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::aircraft {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
// WGS84 defining constants (NIMA TR8350.2, Table 3.1).
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);

// Geodetic -> geocentric (ECEF) by the closed-form textbook formula (TR8350.2, Eq. 4-14).
Eigen::Vector3d Ecef(const Geodetic& g) {
    const double lat = g.latitude_deg * kRadPerDeg, lon = g.longitude_deg * kRadPerDeg;
    const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
    return {(n + g.height_m) * std::cos(lat) * std::cos(lon),
            (n + g.height_m) * std::cos(lat) * std::sin(lon),
            (n * (1.0 - kE2) + g.height_m) * std::sin(lat)};
}

// ECEF difference rotated into East-North-Up at the origin.
Eigen::Vector3d EnuByFormula(const Geodetic& origin, const Geodetic& point) {
    const double lat = origin.latitude_deg * kRadPerDeg, lon = origin.longitude_deg * kRadPerDeg;
    const Eigen::Vector3d d = Ecef(point) - Ecef(origin);
    const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
    const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon),
                                std::cos(lat));
    const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                             std::sin(lat));
    return {east.dot(d), north.dot(d), up.dot(d)};
}

TEST(GeodeticFrame, CalaisFromParisMatchesTheClosedFormEnuToAMillimetre) {
    // GeographicLib's LocalCartesian example: origin Paris (48 deg 50', 2 deg 20'), Calais.
    const Geodetic paris{48.0 + 50.0 / 60.0, 2.0 + 20.0 / 60.0, 0.0};
    const Geodetic calais{50.9, 1.8, 0.0};
    const Eigen::Vector3d enu = GeodeticFrame(paris).ToLocal(calais);
    EXPECT_LT((enu - EnuByFormula(paris, calais)).norm(), 1e-3) << enu.transpose();
    // ~230 km north, ~38 km west, ~4 km below the tangent plane at Paris.
    EXPECT_NEAR(enu.x(), -37.5e3, 0.1e3);
    EXPECT_NEAR(enu.y(), 229.9e3, 0.1e3);
    EXPECT_NEAR(enu.z(), -4.26e3, 0.01e3);
}

TEST(GeodeticFrame, EverestFromTheEquatorAtGreenwichGivesThePublishedGeocentricKilometres) {
    // GeographicLib's Geocentric example: Mt Everest (27.99, 86.93, 8820 m) is at
    // (302, 5636, 2980) km ECEF. From an origin at (0, 0, 0) ENU is (Y, Z, X - a).
    const Eigen::Vector3d enu =
        GeodeticFrame({0.0, 0.0, 0.0}).ToLocal(Geodetic{27.99, 86.93, 8820.0});
    EXPECT_NEAR(enu.x(), 5636e3, 500.0);
    EXPECT_NEAR(enu.y(), 2980e3, 500.0);
    EXPECT_NEAR(enu.z(), 302e3 - kA, 500.0);
}

TEST(GeodeticFrame, HundredthOfADegreeAtTheEquatorSpansThePublishedArcLengths) {
    // A degree of latitude at the equator is 110574 m (meridian arc), of longitude 111320 m
    // (a * pi / 180); over 0.01 deg the chord differs from the arc by < 1e-5 m.
    const GeodeticFrame frame({0.0, 0.0, 0.0});
    EXPECT_NEAR(frame.ToLocal(Geodetic{0.01, 0.0, 0.0}).y(), 1105.74, 0.01);
    EXPECT_NEAR(frame.ToLocal(Geodetic{0.0, 0.01, 0.0}).x(), 1113.20, 0.01);
    // Straight up is local z.
    const Eigen::Vector3d up = frame.ToLocal(Geodetic{0.0, 0.0, 100.0});
    EXPECT_NEAR(up.z(), 100.0, 1e-9);
    EXPECT_NEAR(up.head<2>().norm(), 0.0, 1e-9);
}

TEST(GeodeticFrame, SeededRandomPointsRoundTripToANanodegree) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> lat(-89.0, 89.0), lon(-179.0, 179.0),
        offset(-0.05, 0.05), height(-100.0, 3000.0);
    for (int i = 0; i < 200; ++i) {
        const Geodetic origin{lat(rng), lon(rng), height(rng)};
        const Geodetic p{origin.latitude_deg + offset(rng), origin.longitude_deg + offset(rng),
                         height(rng)};
        const GeodeticFrame frame(origin);
        const Geodetic back = frame.ToGeodetic(frame.ToLocal(p));
        EXPECT_NEAR(back.latitude_deg, p.latitude_deg, 1e-9);
        EXPECT_NEAR(back.longitude_deg, p.longitude_deg, 1e-9);
        EXPECT_NEAR(back.height_m, p.height_m, 1e-6);
        EXPECT_LT((frame.ToLocal(p) - EnuByFormula(origin, p)).norm(), 1e-6);
    }
}

TEST(GeodeticFrame, TrajectoryRoundTripKeepsPositionsAndPassesAttitudeThrough) {
    const GeodeticFrame frame({40.44, -79.94, 250.0});  // Pittsburgh, where the SR100 flew
    const Trajectory local = {{0.0, Pose::FromXyzRpy(0, 0, 0, 0, 0, 0)},
                              {1.0, Pose::FromXyzRpy(12.5, -30.0, 8.0, 0.1, -0.2, 1.3)}};
    const std::vector<GeodeticPose> geodetic = frame.ToGeodeticTrajectory(local);
    EXPECT_NEAR(geodetic[0].position.latitude_deg, 40.44, 1e-12);
    EXPECT_NEAR(geodetic[0].position.height_m, 250.0, 1e-9);
    EXPECT_DOUBLE_EQ(geodetic[1].yaw_rad, 1.3);
    const Trajectory back = frame.ToLocalTrajectory(geodetic);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_DOUBLE_EQ(back[1].t, 1.0);
    EXPECT_LT((back[1].pose.Translation() - local[1].pose.Translation()).norm(), 1e-8);
    EXPECT_DOUBLE_EQ(back[1].pose[Axis::kPitch], -0.2);
}

TEST(GeodeticFrame, OutOfRangeActivationPointThrowsNamingTheField) {
    try {
        GeodeticFrame frame({91.0, 0.0, 0.0});
        FAIL() << "expected sistr::Error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "activation_point.latitude_deg must be in [-90, 90], got 91");
    }
    EXPECT_THROW(GeodeticFrame({0.0, 0.0, 0.0}).ToLocal(Geodetic{0.0, 200.0, 0.0}), Error);
    EXPECT_THROW(GeodeticFrame({0.0, 0.0, NAN}), Error);
}

}  // namespace
}  // namespace sistr::aircraft
