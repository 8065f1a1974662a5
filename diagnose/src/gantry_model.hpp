#pragma once
// What the encoders should read given the setpoints (spec section 5 and the gantry effects of
// section 6), per axis: the axis follows its setpoint with no lag beyond one rig sample, and a
// commanded speed below the axis's minimum does not move it; effects add a first-order lag
// (servo_lag), a speed ceiling (velocity_limit) or a higher minimum (stiction). The residual is
// the encoder's distance outside the interval between the predictions at this sample and the one
// before (the one-sample lag the nominal model allows), scored as Gaussian encoder noise.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"

namespace sistr::diagnose {

struct AxisModel {
    double v_min = 0.0;  // commanded speeds below do not move it
    double v_max =
        std::numeric_limits<double>::infinity();  // the axis chases its setpoint no faster
    double lag_time_constant_s = 0.0;             // first-order lag; 0 none
};

struct GantrySeries {
    std::vector<double> t;
    std::array<std::vector<double>, kAxisCount> cmd, enc;
    double max_commanded_speed[kAxisCount] = {};
};

GantrySeries ToSeries(const std::vector<GantrySample>& samples);

struct AxisScore {
    double nll = 0.0;
    double sum_sq = 0.0;
    std::size_t n = 0;
};

// The predicted true position of `axis` at every sample.
std::vector<double> PredictAxis(const GantrySeries& g, int axis, const AxisModel& model);
AxisScore ScoreAxis(const GantrySeries& g, int axis, const AxisModel& model, double sd,
                    std::vector<float>* residuals = nullptr);

std::string AxisName(int axis);  // "x" ... "yaw"

}  // namespace sistr::diagnose
