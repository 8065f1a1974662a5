// Part of the effect fits (effect_fits.hpp): the gantry effects (servo lag, velocity limit,
// stiction), per axis.
#include <algorithm>
#include <cmath>
#include <limits>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"

namespace sistr::diagnose {

namespace {

double AxisNll(const DiagnoseState& s, int axis, const AxisModel& m) {
    return ScoreAxis(s.Gantry(), axis, m, s.AxisSd(axis)).nll;
}

}  // namespace

std::vector<Candidate> FitAxis(const DiagnoseState& s, const FullModel& cur, int axis,
                               const TakenEffects& taken) {
    std::vector<Candidate> out;
    const GantrySeries& g = s.Gantry();
    const double vmax_cmd = g.max_commanded_speed[axis];
    if (!(vmax_cmd > 0)) return out;
    const AxisModel now = cur.axes[axis];
    const double base = AxisNll(s, axis, now);
    const auto named = static_cast<Axis>(axis);
    const NominalModel::Search& search = s.Nominal().search;
    if (!IsTaken(taken, Effect::kServoLag, named)) {
        auto nll = [&](double log_tau) {
            AxisModel m = now;
            m.lag_time_constant_s = std::exp(log_tau);
            return AxisNll(s, axis, m);
        };
        double start =
            MinimiseOnInterval(nll, std::log(search.lag_min_s), std::log(search.lag_max_s), 40);
        const auto fit =
            FitContinuous([&](std::span<const double> x) { return nll(x[0]); }, {start}, {0.02});
        FullModel m = cur;
        m.axes[axis].lag_time_constant_s = std::exp(fit.x[0]);
        Candidate c =
            Make(ServoLagParams{named, m.axes[axis].lag_time_constant_s}, m, fit.nll - base, 2);
        c.stderr_["time_constant_s"] = fit.stderr_[0] * m.axes[axis].lag_time_constant_s;
        out.push_back(c);
    }
    if (!IsTaken(taken, Effect::kVelocityLimit, named)) {
        auto nll = [&](double v) {
            AxisModel m = now;
            m.v_max = v;
            return AxisNll(s, axis, m);
        };
        const double v = MinimiseOnInterval(nll, search.velocity_min,
                                            vmax_cmd * search.velocity_over_command, 50);
        const double f = nll(v), h = std::max(1e-4, 0.002 * v);
        const double curvature = (nll(v - h) - 2 * f + nll(v + h)) / (h * h);
        FullModel m = cur;
        m.axes[axis].v_max = v;
        Candidate c = Make(VelocityLimitParams{named, v}, m, f - base, 2);
        c.stderr_["v_max"] = curvature > 0 ? 1.0 / std::sqrt(curvature) : NAN;
        out.push_back(c);
    }
    if (!IsTaken(taken, Effect::kStiction, named)) {
        // The threshold can only be told apart between commanded speeds that occur: try each gap.
        std::vector<double> speeds;
        for (std::size_t k = 1; k < g.t.size(); ++k) {
            const double v = std::abs(g.cmd[axis][k] - g.cmd[axis][k - 1]) / (g.t[k] - g.t[k - 1]);
            if (v > 1e-6) speeds.push_back(std::round(v * 1e5) / 1e5);
        }
        std::sort(speeds.begin(), speeds.end());
        speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
        if (speeds.size() > 300) {  // many distinct speeds (ramps): quantiles are enough
            std::vector<double> q;
            for (int i = 0; i < 300; ++i) q.push_back(speeds[speeds.size() * i / 300]);
            q.push_back(speeds.back());
            speeds = q;
        }
        double best = now.v_min, best_nll = base, lo = 0.0, hi = 0.0;
        for (std::size_t i = 0; i < speeds.size(); ++i) {
            if (speeds[i] <= now.v_min) continue;
            const double below = i > 0 ? speeds[i - 1] : 0.0;
            AxisModel m = now;
            m.v_min = 0.5 * (below + speeds[i]) + 1e-9;
            m.v_min = std::max(m.v_min, now.v_min);
            const double v = AxisNll(s, axis, m);
            if (v < best_nll) {
                best_nll = v;
                best = m.v_min;
                lo = below;
                hi = speeds[i];
            }
        }
        if (best > now.v_min) {
            FullModel m = cur;
            m.axes[axis].v_min = best;
            Candidate c = Make(StictionParams{named, best}, m, best_nll - base, 2);
            c.stderr_["v_min"] = (hi - lo) / std::sqrt(12.0);
            out.push_back(c);
        }
    }
    return out;
}

}  // namespace sistr::diagnose
