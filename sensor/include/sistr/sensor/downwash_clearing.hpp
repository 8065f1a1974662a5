#pragma once
// Rotor downwash clearing a cone beneath the rotor (seed paper, section 5 / Fig. 8: the middle
// of the scan saw the ground while one side reported smoke). Wraps another field: inside a
// cone with apex at the rotor hub, axis pointing down the downwash, the extinction is
// multiplied by 1 - clearing * (1 - (theta / theta_half)^2), theta the angle off the axis;
// outside the cone (or beyond its height) it is unchanged.
#include <functional>
#include <memory>

#include "sistr/sensor/obscurant_field.hpp"

namespace sistr::sensor {

struct DownwashCone {
    Eigen::Vector3d apex_w = Eigen::Vector3d::Zero();    // rotor hub, m, world
    Eigen::Vector3d axis_w = -Eigen::Vector3d::UnitZ();  // downwash direction (normalised)
    double half_angle_rad = 0.5;                         // (0, pi/2)
    double height_m = 10.0;                              // along the axis from the apex, > 0
    double clearing = 1.0;  // fraction of the extinction removed on the axis, [0, 1]
    // When set, the rotor moves: the hub's position (world, m) at run time t_s, in place of
    // apex_w (a carriage flying the aircraft's track carries its downwash with it).
    std::function<Eigen::Vector3d(double t_s)> apex_track_w;
};

class DownwashClearing final : public ObscurantField {
  public:
    // Throws sistr::Error on a null field, a zero axis, or parameters out of range.
    DownwashClearing(std::shared_ptr<const ObscurantField> inner, DownwashCone cone);

    double ExtinctionPerM(const Eigen::Vector3d& p_w, double t_s) const override;
    // The factor (in [1 - clearing, 1]) applied to the inner field's extinction at p_w, t_s.
    double TransmissionFactor(const Eigen::Vector3d& p_w, double t_s = 0.0) const;

  private:
    std::shared_ptr<const ObscurantField> inner_;
    DownwashCone cone_;
};

}  // namespace sistr::sensor
