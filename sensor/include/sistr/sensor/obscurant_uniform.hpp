#pragma once
// A uniform obscurant of visibility V (MOR, m; Koschmieder 2 %, alpha = 3.912 / V) filling
// either all space or one axis-aligned box of the world frame; zero extinction outside the box.
#include <optional>

#include "sistr/sensor/obscurant_field.hpp"

namespace sistr::sensor {

class UniformObscurant final : public ObscurantField {
  public:
    // visibility_m > 0 (MOR, m); region_w: the box it fills, or everywhere when empty.
    // Throws sistr::Error on a non-positive visibility or an inverted box.
    explicit UniformObscurant(double visibility_m,
                              std::optional<ObscurantBox> region_w = std::nullopt);

    double ExtinctionPerM(const Eigen::Vector3d& p_w, double t_s) const override;
    double VisibilityM() const { return visibility_m_; }

  private:
    double visibility_m_;
    double extinction_per_m_;
    std::optional<ObscurantBox> region_w_;
};

}  // namespace sistr::sensor
