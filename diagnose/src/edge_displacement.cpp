// The readings at depth edges against the beam angle (sistr/diagnose/edge_displacement.hpp).
#include "sistr/diagnose/edge_displacement.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sistr::diagnose {

EdgeDisplacementTally::EdgeDisplacementTally(double edge_step_m, double misread_m)
    : edge_step_m_(edge_step_m), misread_m_(misread_m) {
    assert(edge_step_m > 0.0 && misread_m > 0.0);
}

void EdgeDisplacementTally::AddScan(std::span<const float> model_m,
                                    std::span<const float> residual_m,
                                    std::span<const double> beam_offset_deg) {
    assert(model_m.size() == residual_m.size() && model_m.size() == beam_offset_deg.size());
    finite_.clear();
    for (float e : residual_m)
        if (std::isfinite(e)) finite_.push_back(e);
    if (finite_.empty()) return;
    const auto mid = finite_.begin() + static_cast<std::ptrdiff_t>(finite_.size() / 2);
    std::nth_element(finite_.begin(), mid, finite_.end());
    const double offset_m = *mid;
    for (std::size_t b = 1; b + 1 < model_m.size(); ++b) {
        const double e = residual_m[b] - offset_m;
        const double here = model_m[b], prev = model_m[b - 1], next = model_m[b + 1];
        if (!std::isfinite(e) || !(std::abs(e) > misread_m_)) continue;
        if (!std::isfinite(here) || !std::isfinite(prev) || !std::isfinite(next)) continue;
        // The side whose surface the reading went toward: its range differs from this beam's by
        // an edge's step, in the reading's direction, and the reading does not overshoot it.
        auto toward = [&](double neighbour) {
            const double step = neighbour - here;
            return e * step > 0.0 && std::abs(step) > edge_step_m_ &&
                   std::abs(e) <= std::abs(step) + misread_m_;
        };
        const bool to_next = toward(next), to_prev = toward(prev);
        if (to_next == to_prev) continue;  // no edge that way, or one each side: no direction
        const double d = to_next ? 1.0 : -1.0, w = beam_offset_deg[b];
        ++misread_;
        sum_dw_ += d * w;
        sum_abs_w_ += std::abs(w);
        sum_w2_ += w * w;
    }
}

EdgeDisplacement EdgeDisplacementTally::Result() const {
    EdgeDisplacement r;
    r.misread = misread_;
    if (sum_abs_w_ > 0.0) r.asymmetry = sum_dw_ / sum_abs_w_;
    if (sum_w2_ > 0.0) r.sigmas = sum_dw_ / std::sqrt(sum_w2_);
    return r;
}

}  // namespace sistr::diagnose
