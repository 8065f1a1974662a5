#pragma once
// Smoke from a candle burning inside a closed enclosure (seed paper, section 3.3: a Superior
// Signal #3C candle issues 40,000 cu ft of smoke over 3 minutes; the SISTR enclosure holds
// 6,840 cu ft; about 20 % of a candle was burnt and, "after some dissipation", the visibility
// was about 15 m).
//
// Model (assumptions stated in docs/obscurants.md):
//  - Concentration c is measured in units of the candle's nominal smoke density c0 (the
//    density at which its rated 40,000 cu ft are counted). A fraction f of a candle burns at
//    the full candle's rate, q = 40,000 cu ft / 180 s of nominal-density smoke, for f * 180 s.
//  - The enclosure is well mixed with a first-order ventilation/dispersal loss:
//      dc/dt = q * s(t) / V_enc - c / tau_v,   s(t) = 1 while burning, 0 otherwise,
//    so a burn without loss leaves c = f * 40,000 / 6,840 (in units of c0).
//  - Above the source a vertical column of radius r_col carries the candle's output rising at
//    w: c_col = (40,000 cu ft / 180 s) / (pi r_col^2 w) while the candle burns (never below
//    the mixed value); after burn-out its excess over the mixed value decays with tau_col (the
//    "dissipation" before the paper's characterisation).
//  - Extinction is proportional to concentration: alpha = k_ext * c (k_ext in 1/m per c0).
//    k_ext is derived from the paper's condition (DeriveExtinctionPerNominalDensity), not set
//    by hand.
#include <optional>

#include "sistr/sensor/obscurant_field.hpp"

namespace sistr::sensor {

inline constexpr double kCandleSmokeVolumeCuFt = 40000.0;    // #3C candle, seed section 3.3
inline constexpr double kCandleBurnTimeS = 180.0;            // "over 3 minutes"
inline constexpr double kSistrEnclosureVolumeCuFt = 6840.0;  // seed section 3.3
inline constexpr double kSeedCandleFraction = 0.2;           // "roughly 20 %"
inline constexpr double kSeedVisibilityM = 15.0;             // "approximately 15 m"

struct CandlePlumeConfig {
    double candle_fraction = kSeedCandleFraction;        // f in (0, 1]
    double t_ignite_s = 0.0;                             // run clock
    Eigen::Vector3d source_w = Eigen::Vector3d::Zero();  // candle position, m, world
    double enclosure_volume_cuft = kSistrEnclosureVolumeCuFt;
    // Ventilation/dispersal time constant of the closed enclosure (s); infinity: no loss.
    // Assumed (the paper gives none): a closed indoor test volume with a slow leak.
    double ventilation_time_constant_s = 1800.0;
    double column_radius_m = 0.3;             // assumed: a candle plume's radius
    double column_rise_speed_m_per_s = 1.0;   // assumed: buoyant rise speed of the plume
    double column_time_constant_s = 60.0;     // assumed: excess-density decay after burn-out
    std::optional<ObscurantBox> enclosure_w;  // where the smoke is; everywhere when empty
    // alpha per unit concentration (1/m per c0); when empty, derived from the seed condition.
    std::optional<double> extinction_per_nominal_density_per_m;
};

class CandlePlume final : public ObscurantField {
  public:
    // Throws sistr::Error on f outside (0, 1], non-positive volumes or time constants.
    explicit CandlePlume(CandlePlumeConfig config = {});

    double ExtinctionPerM(const Eigen::Vector3d& p_w, double t_s) const override;

    // Well-mixed concentration (units of c0) at t_s.
    double MixedConcentration(double t_s) const;
    // Concentration (units of c0) at p_w, t_s: the column above the source or the mixed value.
    double Concentration(const Eigen::Vector3d& p_w, double t_s) const;
    double BurnEndS() const;
    // Concentration in the column while the candle burns (units of c0).
    double ColumnConcentration() const;
    double ExtinctionPerNominalDensity() const { return extinction_per_nominal_density_per_m_; }

  private:
    CandlePlumeConfig config_;
    double extinction_per_nominal_density_per_m_;
};

// The seed paper's characterisation time: once the column's excess has decayed to 5 %
// (3 column time constants after burn-out), taken as the "after some dissipation" of section
// 3.3, when the enclosure was uniform enough to quote one visibility.
double SeedCharacterisationTimeS(const CandlePlumeConfig& config);

// k_ext (1/m per c0) such that the mixed concentration of `config` at the seed's
// characterisation time has MOR visibility_m (Koschmieder 2 %): k = (3.912 / V) / c(t).
double DeriveExtinctionPerNominalDensity(const CandlePlumeConfig& config,
                                         double visibility_m = kSeedVisibilityM);

}  // namespace sistr::sensor
