#include "simulated_scan_source.hpp"

namespace sistr::experiments {

SimulatedScanSource::SimulatedScanSource(TruePoseHistory& poses, sensor::MeasurementModel model,
                                         std::uint64_t seed, double end_t_s,
                                         Eigen::Vector3d* rotor_hub_w)
    : poses_(poses),
      model_(std::move(model)),
      rng_(seed),
      end_t_s_(end_t_s),
      rotor_hub_w_(rotor_hub_w) {
    ranges_.resize(static_cast<std::size_t>(model_.BeamCount()));
}

bool SimulatedScanSource::Measure(double t_s, const sensor::LmsVariant& variant,
                                  sensor::MeasuredScan& scan) {
    if (t_s > end_t_s_) return false;
    if (variant.BeamCount() != model_.BeamCount()) {
        problem_ = "the LMS200 was set to " + std::to_string(variant.BeamCount()) +
                   " beams but the experiment's sensor has " + std::to_string(model_.BeamCount());
        return false;
    }
    const std::optional<Pose> pose = poses_.WaitForPoseAt(t_s);
    if (!pose) return false;
    if (rotor_hub_w_ != nullptr) *rotor_hub_w_ = pose->Translation();
    model_.SimulateScan(*pose, t_s, rng_, ranges_);
    scan.t_s = t_s;
    scan.values.resize(ranges_.size());
    // The model's ranges are in the units up to max_range_m, 0 for no echo within it: the
    // source contract's "above maximum" (scan_source.hpp), which the device encodes for its mode.
    for (std::size_t b = 0; b < ranges_.size(); ++b) {
        scan.values[b] = ranges_[b] == 0 ? sensor::kScanAboveMaximum : ranges_[b];
    }
    return true;
}

std::string SimulatedScanSource::Problem() const { return problem_; }

}  // namespace sistr::experiments
