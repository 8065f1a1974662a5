#include "obscurant_factory.hpp"

#include <cmath>

#include "sistr/sensor/downwash_clearing.hpp"
#include "sistr/sensor/obscurant_uniform.hpp"
#include "sistr/sensor/plume_candle.hpp"
#include "sistr/sensor/smoke_obscurant.hpp"

namespace sistr::experiments {
namespace {
// Downwash reaches this far below the hub: further than the LMS200's 8 m in mm mode.
constexpr double kDownwashReachM = 10.0;

class TimelineObscurant final : public sensor::BeamObscurant {
  public:
    struct Entry {
        double t_s;
        std::shared_ptr<const sensor::BeamObscurant> obscurant;  // null: clear air
    };
    explicit TimelineObscurant(std::vector<Entry> entries) : entries_(std::move(entries)) {}

    sensor::BeamOutcome Apply(const sensor::BeamRay& ray, double target_range_m,
                              double reflectivity, std::mt19937_64& rng) const override {
        const Entry* now = &entries_.front();
        for (const Entry& e : entries_) {
            if (e.t_s <= ray.t_s) now = &e;
        }
        if (!now->obscurant) return {sensor::BeamOutcomeKind::kTarget, target_range_m};
        return now->obscurant->Apply(ray, target_range_m, reflectivity, rng);
    }

  private:
    std::vector<Entry> entries_;  // by time, the first at t = 0
};

}  // namespace

std::shared_ptr<const sensor::BeamObscurant> MakeObscurantTimeline(
    const std::vector<ObscurantChange>& changes, double max_range_m,
    const std::function<Eigen::Vector3d(double t_s)>& rotor_hub_w) {
    if (changes.size() == 1)
        return MakeObscurant(changes.front().obscurant, max_range_m, rotor_hub_w);
    std::vector<TimelineObscurant::Entry> entries;
    bool any = false;
    for (const ObscurantChange& c : changes) {
        entries.push_back({c.t_s, MakeObscurant(c.obscurant, max_range_m, rotor_hub_w)});
        any = any || entries.back().obscurant != nullptr;
    }
    if (!any) return nullptr;
    return std::make_shared<TimelineObscurant>(std::move(entries));
}

std::shared_ptr<const sensor::BeamObscurant> MakeObscurant(
    const ObscurantConfig& config, double max_range_m,
    std::function<Eigen::Vector3d(double t_s)> rotor_hub_w) {
    std::shared_ptr<const sensor::ObscurantField> field;
    switch (config.type) {
        case ObscurantType::kNone:
            return nullptr;
        case ObscurantType::kUniform: {
            std::optional<sensor::ObscurantBox> region;
            if (config.region)
                region = sensor::ObscurantBox{config.region->first, config.region->second};
            field = std::make_shared<sensor::UniformObscurant>(config.visibility_m, region);
            break;
        }
        case ObscurantType::kCandle: {
            sensor::CandlePlumeConfig candle;
            candle.candle_fraction = config.candle_fraction;
            candle.t_ignite_s = config.ignite_s;
            candle.source_w = config.candle_position;
            field = std::make_shared<sensor::CandlePlume>(candle);
            break;
        }
    }
    if (config.downwash) {
        sensor::DownwashCone cone;
        cone.axis_w = -Eigen::Vector3d::UnitZ();
        cone.half_angle_rad = config.downwash->half_angle_deg * M_PI / 180.0;
        cone.height_m = kDownwashReachM;
        cone.clearing = config.downwash->clearing;
        cone.apex_track_w = std::move(rotor_hub_w);
        field = std::make_shared<sensor::DownwashClearing>(field, cone);
    }
    sensor::SmokeObscurantConfig smoke = sensor::CalibratedSmokeObscurantConfig();
    // A little past the reach, so that noise can bring a return from just beyond it back in.
    smoke.max_range_m = max_range_m + 0.1;
    return std::make_shared<sensor::SmokeObscurant>(field, smoke);
}

}  // namespace sistr::experiments
