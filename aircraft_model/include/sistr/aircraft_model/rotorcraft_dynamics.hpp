#pragma once
// Rigid-body (6 DOF) rotorcraft model in the local frame of the activation point (x east,
// y north, z up, metres) with body axes x forward, y left, z up and attitude
// R_local_body = Rz(yaw) Ry(pitch) Rx(roll), the recording format's convention.
//
//   thrust:    dT/dt     = (collective * T_max - T) / tau_T           (actuator lag)
//   attitude:  dphi/dt   = (cyclic_lat * tilt_max - phi) / tau_att    (onboard stabilisation)
//              dtheta/dt = (cyclic_lon * tilt_max - theta) / tau_att
//   heading:   dr/dt     = (pedal * r_max - r) / tau_r,  dpsi/dt = r
//   motion:    m dv/dt   = R (0, 0, T) - R D R^T v - m g e_z,         dp/dt = v
//
// with D = diag(c_h, c_h, c_v) the linear drag of the body (RotorcraftParams). The attitude is
// the closed-loop response of the SR100's own stabilisation, so rotor flapping and the inertia
// tensor do not appear (docs/aircraft-model.md explains the choice).
#include <Eigen/Core>

#include "sistr/aircraft_model/flight_plan.hpp"
#include "sistr/aircraft_model/rotorcraft_params.hpp"

namespace sistr::aircraft {

struct RotorcraftState {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // local frame
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // local frame
    double roll_rad = 0.0;
    double pitch_rad = 0.0;       // + nose down (body y points left)
    double yaw_rad = 0.0;         // counter-clockwise from east
    double yaw_rate_radps = 0.0;  // d(yaw)/dt
    double thrust_n = 0.0;        // rotor thrust along body z, after the actuator lag
};

// The time derivative of every RotorcraftState field, stored in the same layout.
using RotorcraftStateRate = RotorcraftState;

class RotorcraftDynamics {
  public:
    // Throws sistr::Error if params are invalid.
    explicit RotorcraftDynamics(const RotorcraftParams& params);

    RotorcraftStateRate Derivative(const RotorcraftState& state, const StickInputs& inputs) const;
    // One classical Runge-Kutta (RK4) step of dt_s > 0 with the inputs held.
    RotorcraftState Step(const RotorcraftState& state, const StickInputs& inputs,
                         double dt_s) const;

    const RotorcraftParams& params() const { return params_; }

  private:
    RotorcraftParams params_;
    double mass_kg_;
    double max_thrust_n_;
};

}  // namespace sistr::aircraft
