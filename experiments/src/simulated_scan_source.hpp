#pragma once
// The emulated LMS200's measurements in a run on the built-in emulators: the measurement model
// cast from the true carriage pose at each scan's time (the recording format's nominal model
// takes scans from the true pose; only the encoders carry noise).
#include <atomic>
#include <cstdint>
#include <random>
#include <string>

#include "sistr/sensor/measurement_model.hpp"
#include "sistr/sensor/scan_source.hpp"
#include "true_pose_history.hpp"

namespace sistr::experiments {

class SimulatedScanSource : public sensor::ScanSource {
  public:
    // Scans after end_t_s are not taken (the run is over then). `rotor_hub_w` (may be null)
    // receives the carriage position of each scan before it is simulated, for the downwash.
    SimulatedScanSource(TruePoseHistory& poses, sensor::MeasurementModel model, std::uint64_t seed,
                        double end_t_s, Eigen::Vector3d* rotor_hub_w = nullptr);

    bool Measure(double t_s, const sensor::LmsVariant& variant,
                 sensor::MeasuredScan& scan) override;

    // Why the source stopped early ("" when it did not), for the run's message.
    std::string Problem() const;

  private:
    TruePoseHistory& poses_;
    sensor::MeasurementModel model_;
    std::mt19937_64 rng_;
    double end_t_s_;
    std::vector<std::uint16_t> ranges_;
    std::string problem_;
    Eigen::Vector3d* rotor_hub_w_;
};

}  // namespace sistr::experiments
