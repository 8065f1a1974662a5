#pragma once
// The working state of one diagnosis: the recording's observations, the geometry, the subsets
// the fits run on, and a complete model (nominal plus the effects chosen so far), with the
// likelihood of the whole recording under it.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "gantry_model.hpp"
#include "scan_geometry.hpp"
#include "scan_likelihood.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

struct FullModel {
    GeometryParams geometry;
    RangeModel range;
    std::array<AxisModel, kAxisCount> axes;
};

struct Evaluation {
    double scan_nll = 0.0, gantry_nll = 0.0;
    ModelFit fit;
    double Nll() const { return scan_nll + gantry_nll; }
};

class DiagnoseState {
  public:
    DiagnoseState(const recording::Recording& recording, const NominalModel& nominal);

    const NominalModel& Nominal() const { return nominal_; }
    bool HasScans() const { return geometry_ != nullptr; }
    const ScanObservations& Observations() const { return obs_; }
    const ScanGeometry& Geometry() const { return *geometry_; }
    const GantrySeries& Gantry() const { return gantry_; }
    FullModel NominalModelState() const;
    double AxisSd(int axis) const {
        return axis < 3 ? nominal_.encoder_sd_m : nominal_.encoder_sd_rad;
    }

    // Every scan, the fit subset (evenly spaced, at most ~600 scans) and scans within a time span.
    const std::vector<std::uint32_t>& AllScans() const { return all_scans_; }
    const std::vector<std::uint32_t>& FitScans() const { return fit_scans_; }
    std::vector<std::uint32_t> ScansBetween(double t0, double t1) const;
    double FitScale() const;  // all samples / fit samples

    ScanPrediction Predict(const GeometryParams& g, const std::vector<std::uint32_t>& scans) const;
    // The whole recording under `model`: uses the cached full prediction when the geometry is it.
    Evaluation Evaluate(const FullModel& model, std::vector<float>* sample_nll = nullptr,
                        std::vector<float>* residual_m = nullptr);
    const ScanPrediction& FullPrediction(const GeometryParams& g);
    std::size_t SampleCount() const;  // scan samples + gantry samples x axes

  private:
    NominalModel nominal_;
    ScanObservations obs_;
    std::unique_ptr<ScanGeometry> geometry_;
    GantrySeries gantry_;
    std::vector<std::uint32_t> all_scans_, fit_scans_;
    std::vector<float> pose_sd_, edge_alt_,
        edge_share_;  // per sample of every scan, nominal geometry
    std::optional<GeometryParams> cached_geometry_;
    ScanPrediction cached_full_;
};

bool SameGeometry(const GeometryParams& a, const GeometryParams& b);

}  // namespace sistr::diagnose
