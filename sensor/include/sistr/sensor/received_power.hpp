#pragma once
// Received power of one beam (Hahner et al., ICCV 2021, "Fog Simulation on Real LiDAR Point
// Clouds", section 3), in units of C_A * P0 (the system constant times peak pulse power).
//
//   pulse:       P0(t) = P0 sin^2(pi t / (2 tau_H)),  0 <= t <= 2 tau_H
//   overlap:     xi(r) = 0 (r < r1), (r - r1) / (r2 - r1) (r1 <= r <= r2), 1 (r > r2)
//   hard target: P_hard(R) = (Gamma / pi) xi(R0) / R0^2 exp(-2 tau(R0))
//                              sin^2(pi (R - R0) / (c tau_H))
//   soft return: P_soft(R) = integral_{r1}^{min(R, R0)} sin^2(pi (R - r) / (c tau_H))
//                              beta(r) xi(r) exp(-2 tau(r)) / r^2 dr
// with R = c t / 2 the receive time in range units and tau(r) = integral_0^r alpha ds (their
// exp(-2 alpha R) generalised to a non-uniform field). The soft integral is Hahner's eq. written
// over scatter range r = R - c t / 2 (their dt integral times c / 2, which makes the units of
// beta (1/(m sr)) and beta0 = Gamma / pi (1/sr) consistent). Backscatter follows extinction:
// beta(r) = (beta * MOR) alpha(r) / 3.912 (Hahner: beta = 0.046 / MOR).
//
// A hard echo peaks at R = R0 + c tau_H / 2; the device's range is the echo's peak time in
// range units minus c tau_H / 2 (its time origin calibrated on hard targets), and that is what
// the peaks below report.
#include "sistr/sensor/extinction_profile.hpp"

namespace sistr::sensor {

inline constexpr double kSpeedOfLightMPerS = 299792458.0;

struct ReceivedPowerConfig {
    double pulse_half_width_s = 20e-9;            // tau_H (Hahner 2021 default)
    double overlap_full_range_m = 1.0;            // r2 (Hahner: 1.0 m; fitted: calibration file)
    double overlap_ramp_m = 0.1;                  // r2 - r1 (Hahner: 1.0 - 0.9 m)
    double backscatter_times_mor_per_sr = 0.046;  // beta * MOR (Hahner 2021 default)
};

struct EchoPeak {
    double range_m = 0.0;  // device range of the peak, m
    double power = 0.0;    // peak power, units of C_A P0
};

class ReceivedPowerModel {
  public:
    // Throws sistr::Error on non-positive pulse width, ramp or r1 = r2 - ramp < 0.
    explicit ReceivedPowerModel(ReceivedPowerConfig config = {});

    const ReceivedPowerConfig& Config() const { return config_; }
    double Overlap(double range_m) const;  // xi(r)
    double PulseLengthM() const;           // c tau_H
    // Peak of the hard echo of a target at target_range_m with diffuse reflectivity in [0, 1]
    // behind the profile's obscurant (range = target range).
    EchoPeak HardEcho(const ExtinctionProfile& profile, double target_range_m,
                      double reflectivity) const;
    // The same target in clear air.
    double ClearHardEchoPower(double target_range_m, double reflectivity) const;
    // The soft return at device range echo_range_m, the volume in front of target_range_m.
    double SoftPower(const ExtinctionProfile& profile, double target_range_m,
                     double echo_range_m) const;
    // The soft return's global maximum (power 0 when the profile is clear before the target).
    EchoPeak SoftPeak(const ExtinctionProfile& profile, double target_range_m) const;

  private:
    ReceivedPowerConfig config_;
};

}  // namespace sistr::sensor
