#pragma once
// Issue 22 part 1: an effect is named only where the recording can show it. A candidate's gain in
// likelihood is not evidence of its physics where the recording holds nothing that physics would
// leave: a latency without motion across depth edges, a footprint without edges under the beams
// or whose edge readings move with the beam's angle (a scale error of the angles moves them so),
// a wider noise over residuals that are a function of some variable, a bias or scale whose form
// does not fit the shape of the residual, a mount that imitates an incidence or range law, smoke
// without smoke's short returns, stiction where the encoders did move. Each gate gives the reason
// a candidate is not named ("" when the recording shows it); the thresholds are the nominal model
// file's diagnose.identify (docs/diagnose.md section 4b).
#include <optional>
#include <string>
#include <vector>

#include "effect_fits.hpp"
#include "locate.hpp"

namespace sistr::diagnose {

class IdentifiabilityGates {
  public:
    // `residual_m` is `cur`'s (scan-major over every scan), `regions` the scans regions it
    // leaves; the correlates are taken over those regions (the whole recording when none).
    IdentifiabilityGates(DiagnoseState& s, const FullModel& cur,
                         const std::vector<float>& residual_m,
                         const std::vector<ScanRegionStats>& regions);

    // Why the recording cannot show `c`; "" when it can.
    std::string WhyNot(const Candidate& c);

  private:
    std::string NoiseIsNoise();
    std::string ShapeFits(const Candidate& c);
    std::string MountConstrained(const Candidate& c);
    std::string MotionAcrossEdges(const Candidate& c);
    std::string EdgesMisreadAlike();
    std::string SmokeSignature(const Candidate& c);
    std::string EncodersStuck(const Candidate& c);

    DiagnoseState& s_;
    const FullModel& cur_;
    const std::vector<float>& residual_m_;
    std::vector<DiagnosisRegion> regions_;
    std::optional<Correlate> strongest_;  // of cur's residual, once asked
};

}  // namespace sistr::diagnose
