#pragma once
// GeodeticFrame converts between WGS84 geodetic coordinates (latitude, longitude, height above
// the ellipsoid) and the aircraft model's local frame: a local Cartesian East-North-Up frame in
// metres whose origin is the activation point, the point where the aircraft was switched on
// (the SR100 reports its position relative to it, seed paper Sect. 5). It wraps
// GeographicLib::LocalCartesian, which is exact (via geocentric coordinates, no flat-earth
// approximation), so ENU z is along the ellipsoid normal at the origin only.
//
// Units and ranges: latitude_deg in [-90, 90], longitude_deg in [-180, 180], height_m in
// [-12000, 100000] (metres above the WGS84 ellipsoid, not above the geoid); local positions in
// metres, finite. Attitudes (roll, pitch, yaw) are relative to the origin's ENU axes and pass
// through unchanged: over the few hundred metres of a flight the ENU axes at the aircraft turn
// by microradians. Invalid input throws sistr::Error.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sistr/core/trajectory.hpp"

namespace sistr::aircraft {

struct Geodetic {
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
    double height_m = 0.0;
};

// One row of a trajectory reported geodetically.
struct GeodeticPose {
    double t = 0.0;  // s from the start of the flight
    Geodetic position;
    double roll_rad = 0.0;
    double pitch_rad = 0.0;
    double yaw_rad = 0.0;  // counter-clockwise from east at the activation point
};

class GeodeticFrame {
  public:
    explicit GeodeticFrame(const Geodetic& activation_point);
    GeodeticFrame(const GeodeticFrame& other);
    GeodeticFrame& operator=(const GeodeticFrame& other);
    GeodeticFrame(GeodeticFrame&&) noexcept;
    GeodeticFrame& operator=(GeodeticFrame&&) noexcept;
    ~GeodeticFrame();

    // Geodetic -> local ENU metres.
    Eigen::Vector3d ToLocal(const Geodetic& point) const;
    // Local ENU metres -> geodetic; longitude in [-180, 180].
    Geodetic ToGeodetic(const Eigen::Vector3d& p_local_m) const;

    // Whole poses and trajectories: positions converted, time and attitude passed through.
    Pose ToLocalPose(const GeodeticPose& pose) const;
    GeodeticPose ToGeodeticPose(const TimedPose& pose) const;
    Trajectory ToLocalTrajectory(const std::vector<GeodeticPose>& poses) const;
    std::vector<GeodeticPose> ToGeodeticTrajectory(const Trajectory& trajectory) const;

    const Geodetic& activation_point() const { return activation_point_; }

  private:
    struct Impl;  // holds the GeographicLib::LocalCartesian, kept out of this header
    Geodetic activation_point_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sistr::aircraft
