#pragma once
// One pair of consecutive scans in the calibration against odometry (odometry_calibration.hpp):
//   e = [ (dp_scans - R(-theta_a) (p_b - p_a)) / sd_t ;  wrap(dtheta_scans - (yaw_b - yaw_a)) /
//   sd_h ]
// with p, theta the sensor's position and heading by the odometry at the scan's true time
// (stamp - tau) and the mount turned by delta: p = o + R(yaw) m, theta = yaw + mu + delta.
// Parameters: {tau (s), delta (rad)}.
#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sistr::diagnose {

// The odometry as the fit reads it: planar, heading unwrapped, times increasing, and each
// sample's rate (the chord through its neighbours, Catmull-Rom's tangent): the fit interpolates
// by cubic Hermite segments. Straight lines between the samples put a kink at every sample, and
// where the scans are stamped on samples (Intel's are) the cost has its minimum in a kink, which
// no standard error describes (a jackknife of it gave 0.1-0.3 ms where the halves differ by 4).
struct PlanarOdometry {
    std::vector<double> t, x, y, yaw;
    std::vector<double> vx, vy, vyaw;  // per second
};

// The scans' relative motion of a pair, in the first scan's sensor frame.
struct ScanPairMotion {
    double t_a = 0.0, t_b = 0.0;  // stamps, s
    Eigen::Vector2d dp_m = Eigen::Vector2d::Zero();
    double dtheta_rad = 0.0;  // wrapped to (-pi, pi]
};

struct PlanarMount {
    double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

class OdometryMotionCost {
  public:
    static constexpr int kResiduals = 3;

    OdometryMotionCost(const PlanarOdometry& odometry, const ScanPairMotion& pair,
                       const PlanarMount& mount, double sd_translation_m, double sd_heading_rad)
        : odometry_(odometry),
          pair_(pair),
          mount_(mount),
          sd_t_(sd_translation_m),
          sd_h_(sd_heading_rad) {}

    template <typename T>
    bool operator()(const T* parameters, T* residual) const {
        const T& tau = parameters[0];
        const T& delta = parameters[1];
        T xa, ya, yaw_a, xb, yb, yaw_b;
        At(T(pair_.t_a) - tau, xa, ya, yaw_a);
        At(T(pair_.t_b) - tau, xb, yb, yaw_b);
        using std::cos, std::sin;
        const T pax = xa + cos(yaw_a) * mount_.x_m - sin(yaw_a) * mount_.y_m;
        const T pay = ya + sin(yaw_a) * mount_.x_m + cos(yaw_a) * mount_.y_m;
        const T pbx = xb + cos(yaw_b) * mount_.x_m - sin(yaw_b) * mount_.y_m;
        const T pby = yb + sin(yaw_b) * mount_.x_m + cos(yaw_b) * mount_.y_m;
        const T theta_a = yaw_a + mount_.yaw_rad + delta;
        const T dx = pbx - pax, dy = pby - pay;
        const T c = cos(theta_a), s = sin(theta_a);
        residual[0] = (pair_.dp_m.x() - (c * dx + s * dy)) / sd_t_;
        residual[1] = (pair_.dp_m.y() - (-s * dx + c * dy)) / sd_t_;
        T heading = pair_.dtheta_rad - (yaw_b - yaw_a);
        heading -= 2.0 * std::numbers::pi * std::round(Value(heading) / (2.0 * std::numbers::pi));
        residual[2] = heading / sd_h_;
        return true;
    }

    static ceres::CostFunction* Create(const PlanarOdometry& odometry, const ScanPairMotion& pair,
                                       const PlanarMount& mount, double sd_translation_m,
                                       double sd_heading_rad) {
        return new ceres::AutoDiffCostFunction<OdometryMotionCost, kResiduals, 2>(
            new OdometryMotionCost(odometry, pair, mount, sd_translation_m, sd_heading_rad));
    }

  private:
    static double Value(double v) { return v; }
    template <int N>
    static double Value(const ceres::Jet<double, N>& v) {
        return v.a;
    }

    // Linear interpolation between the samples around `time` (the end segments extended).
    template <typename T>
    void At(const T& time, T& x, T& y, T& yaw) const {
        const std::vector<double>& t = odometry_.t;
        const auto upper = std::upper_bound(t.begin(), t.end(), Value(time));
        const std::size_t i = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
            upper - t.begin() - 1, 0, static_cast<std::ptrdiff_t>(t.size()) - 2));
        const double h = t[i + 1] - t[i];
        const T f = (time - t[i]) / h;
        const T f2 = f * f, f3 = f2 * f;
        const T h00 = 2.0 * f3 - 3.0 * f2 + 1.0, h10 = f3 - 2.0 * f2 + f;
        const T h01 = -2.0 * f3 + 3.0 * f2, h11 = f3 - f2;
        const auto hermite = [&](const std::vector<double>& p, const std::vector<double>& v) {
            return h00 * p[i] + h10 * (h * v[i]) + h01 * p[i + 1] + h11 * (h * v[i + 1]);
        };
        x = hermite(odometry_.x, odometry_.vx);
        y = hermite(odometry_.y, odometry_.vy);
        yaw = hermite(odometry_.yaw, odometry_.vyaw);
    }

    const PlanarOdometry& odometry_;
    ScanPairMotion pair_;
    PlanarMount mount_;
    double sd_t_, sd_h_;
};

}  // namespace sistr::diagnose
