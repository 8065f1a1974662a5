#pragma once
// Obscurant physics for one beam: a field of extinction sampled along the ray, turbulent
// density fluctuation, the Hahner et al. received-power model and a detection rule.
//
// Detection (documented in docs/obscurants.md): the receiver sees two echoes, the volume
// (soft) return at its peak range and the hard target's return at the target range. An echo
// is detectable when its peak power reaches the threshold; the device reports the first
// detectable echo along the beam (kFirstAboveThreshold, the LMS200's first-echo timing) or
// the strongest detectable one (kStrongestAboveThreshold), else no return (kLost, range
// infinity).
// The threshold is the clear-air return of the LMS200's rated reference target: 10 %
// reflectivity at 10 m (SICK LMS200 technical description), P_thr = (0.1 / pi) / (10 m)^2.
// A target whose clear-air return is already below it is left to the measurement model's
// nominal reach; attenuation removes a target only by pushing its return below the threshold.
// Where the beam meets no obscurant at all the outcome is the target at its exact range.
#include <memory>

#include "sistr/sensor/beam_obscurant.hpp"
#include "sistr/sensor/obscurant_field.hpp"
#include "sistr/sensor/received_power.hpp"
#include "sistr/sensor/smoke_fluctuation.hpp"

namespace sistr::sensor {

enum class DetectionRule { kFirstAboveThreshold, kStrongestAboveThreshold };

inline constexpr double kLmsReferenceReflectivity = 0.1;  // LMS200 rated: 10 % at 10 m
inline constexpr double kLmsReferenceRangeM = 10.0;

struct SmokeObscurantConfig {
    ReceivedPowerConfig power;
    SmokeFluctuationConfig fluctuation;
    DetectionRule rule = DetectionRule::kFirstAboveThreshold;
    double reference_reflectivity = kLmsReferenceReflectivity;
    double reference_range_m = kLmsReferenceRangeM;
    double range_step_m = 0.01;  // cell length of the beam's extinction profile
    double max_range_m = 81.91;  // LMS200 reach in cm mode (protocol reference)

    double ThresholdPower() const;  // units of C_A P0
};

// The calibrated defaults: the fixed literature values above with the fitted parameters of
// sensor/data/obscurant_calibration.json (embedded at build time).
SmokeObscurantConfig CalibratedSmokeObscurantConfig();

class SmokeObscurant final : public BeamObscurant {
  public:
    // Throws sistr::Error on a null field or invalid configuration.
    explicit SmokeObscurant(std::shared_ptr<const ObscurantField> field,
                            SmokeObscurantConfig config = CalibratedSmokeObscurantConfig());

    BeamOutcome Apply(const BeamRay& ray, double target_range_m, double target_reflectivity,
                      std::mt19937_64& rng) const override;

    // Apply() with the fluctuation's unit normals supplied (common random numbers).
    BeamOutcome ApplyWithNormals(const BeamRay& ray, double target_range_m,
                                 double target_reflectivity,
                                 std::span<const double> unit_normals) const;
    // Cells of the profile Apply() samples for a target at target_range_m.
    std::size_t ProfileCellCount(double target_range_m) const;

    const SmokeObscurantConfig& Config() const { return config_; }

  private:
    BeamOutcome Detect(const ExtinctionProfile& profile, double target_range_m,
                       double target_reflectivity) const;

    std::shared_ptr<const ObscurantField> field_;
    SmokeObscurantConfig config_;
    ReceivedPowerModel power_;
};

}  // namespace sistr::sensor
