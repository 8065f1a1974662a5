#include "gantry_model.hpp"

#include <algorithm>
#include <cmath>

namespace sistr::diagnose {

GantrySeries ToSeries(const std::vector<GantrySample>& samples) {
    GantrySeries g;
    g.t.reserve(samples.size());
    for (const GantrySample& s : samples) {
        g.t.push_back(s.t);
        for (int a = 0; a < kAxisCount; ++a) {
            g.cmd[a].push_back(s.commanded.values[a]);
            g.enc[a].push_back(s.encoder.values[a]);
        }
    }
    for (int a = 0; a < kAxisCount; ++a) {
        for (std::size_t k = 1; k < g.t.size(); ++k) {
            const double v = std::abs(g.cmd[a][k] - g.cmd[a][k - 1]) / (g.t[k] - g.t[k - 1]);
            g.max_commanded_speed[a] = std::max(g.max_commanded_speed[a], v);
        }
    }
    return g;
}

std::vector<double> PredictAxis(const GantrySeries& g, int axis, const AxisModel& m) {
    const auto& cmd = g.cmd[axis];
    std::vector<double> p(cmd.size());
    if (cmd.empty()) return p;
    double wanted = cmd[0];  // where the axis is going: the setpoint, less motion too slow to make
    double at = cmd[0];      // where it is
    p[0] = at;
    for (std::size_t k = 1; k < cmd.size(); ++k) {
        const double dt = g.t[k] - g.t[k - 1];
        const double step = cmd[k] - cmd[k - 1];
        // Stiction: motion commanded slower than v_min is not made, and not made up later.
        if (std::abs(step) >= m.v_min * dt * (1.0 - 1e-9)) wanted += step;
        double next = wanted;
        if (m.lag_time_constant_s > 0.0)
            next = at + (wanted - at) * (1.0 - std::exp(-dt / m.lag_time_constant_s));
        const double reach = m.v_max * dt;
        next = at + std::clamp(next - at, -reach, reach);
        at = next;
        p[k] = at;
    }
    return p;
}

AxisScore ScoreAxis(const GantrySeries& g, int axis, const AxisModel& m, double sd,
                    std::vector<float>* residuals) {
    const std::vector<double> p = PredictAxis(g, axis, m);
    const auto& enc = g.enc[axis];
    AxisScore score;
    if (residuals) residuals->assign(p.size(), 0.0f);
    const double log_norm = std::log(sd) + 0.5 * std::log(2 * M_PI);
    for (std::size_t k = 0; k < p.size(); ++k) {
        const double lo = k > 0 ? std::min(p[k - 1], p[k]) : p[k];
        const double hi = k > 0 ? std::max(p[k - 1], p[k]) : p[k];
        const double e = enc[k] < lo ? enc[k] - lo : enc[k] > hi ? enc[k] - hi : 0.0;
        score.nll += 0.5 * (e / sd) * (e / sd) + log_norm;
        score.sum_sq += e * e;
        ++score.n;
        if (residuals) (*residuals)[k] = static_cast<float>(e);
    }
    return score;
}

std::string AxisName(int axis) {
    static const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
    return names[axis];
}

}  // namespace sistr::diagnose
