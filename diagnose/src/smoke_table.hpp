#pragma once
// What uniform smoke of visibility V does to a beam whose target is r away, tabulated once from
// sensor/'s physical smoke model (SmokeObscurant over a UniformObscurant, the calibration of
// docs/obscurants.md) by Monte Carlo: the probability that the target's return is detected, and
// that nothing is (a no-return); the rest are volume (backscatter) returns.
#include <vector>

namespace sistr::diagnose {

struct SmokeOutcome {
    double target = 1.0;
    double lost = 0.0;
    double smoke = 0.0;
};

class SmokeTable {
  public:
    static const SmokeTable& Get();  // built on first use (about 0.3 s)
    // Interpolated in log V and r; r = +inf: no target within reach.
    SmokeOutcome At(double visibility_m, double target_range_m) const;
    static constexpr double kMinVisibility = 1.0, kMaxVisibility = 400.0;
    // Where this physics puts the volume return (median range, m) for a beam with no target.
    double SmokeReturnRange(double visibility_m) const;
    // The visibility whose volume return sits at `range_m` (the saturated case, where no target
    // return is left to measure the attenuation by).
    double VisibilityForSmokeReturn(double range_m) const;

  private:
    SmokeTable();
    std::vector<double> log_v_, r_;
    std::vector<SmokeOutcome> cells_;
    std::vector<double>
        smoke_range_;  // per visibility  // [v][r], r_.size() + 1 columns: the last is "no target"
};

}  // namespace sistr::diagnose
