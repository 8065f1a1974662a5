#pragma once
// What the air between the scanner and the first surface does to one beam: the hook through
// which obscurant physics (smoke, fog, dust) enters the measurement model. Clear air is the
// absence of an obscurant.
#include <Eigen/Core>
#include <limits>
#include <random>

namespace sistr::sensor {

struct BeamRay {
    Eigen::Vector3d origin_w = Eigen::Vector3d::Zero();      // world frame, m
    Eigen::Vector3d direction_w = Eigen::Vector3d::UnitX();  // unit vector
    double t_s = 0.0;                                        // run clock
};

enum class BeamOutcomeKind {
    kTarget,  // the hard target's return is detected (range = target range)
    kLost,    // nothing crosses the detection threshold: no return
    kSmoke,   // the volume (backscatter) return is detected first (range = where)
};

struct BeamOutcome {
    BeamOutcomeKind kind = BeamOutcomeKind::kTarget;
    double range_m = 0.0;  // before the clear-air range noise and rounding
};

class BeamObscurant {
  public:
    virtual ~BeamObscurant() = default;
    // target_range_m: distance to the first surface along the ray (infinity when none within
    // the scanner's reach); target_reflectivity: that surface's diffuse reflectivity in [0, 1].
    virtual BeamOutcome Apply(const BeamRay& ray, double target_range_m, double target_reflectivity,
                              std::mt19937_64& rng) const = 0;
};

}  // namespace sistr::sensor
