#pragma once
// An obscurant (smoke, fog, dust) as a field of extinction coefficient alpha(p_W, t) in 1/m,
// world frame, run clock. Backscatter is taken proportional to extinction (same particles),
// so the field's one scalar sets both (see received_power.hpp).
#include <Eigen/Core>

namespace sistr::sensor {

// An axis-aligned box in the world frame, m.
struct ObscurantBox {
    Eigen::Vector3d min_w = Eigen::Vector3d::Zero();
    Eigen::Vector3d max_w = Eigen::Vector3d::Zero();

    bool Contains(const Eigen::Vector3d& p_w) const {
        return (p_w.array() >= min_w.array()).all() && (p_w.array() <= max_w.array()).all();
    }
};

class ObscurantField {
  public:
    virtual ~ObscurantField() = default;
    // Extinction coefficient (1/m, >= 0) at p_w (m, world) at t_s (s, run clock).
    virtual double ExtinctionPerM(const Eigen::Vector3d& p_w, double t_s) const = 0;
};

}  // namespace sistr::sensor
