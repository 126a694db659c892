// wallpush/design.cpp: eqs. 11-17 and 24-25 (see header).
#include "wallpush/design.hpp"

#include <cmath>

#include "wallpush/registry.hpp"

namespace wallpush {

double design_pitch(const VehicleParams& v, double force_lo, double force_hi) {
  return 0.5 * (pitch_for_force(v, force_lo) + pitch_for_force(v, force_hi));  // eq. 12
}

void contact_yaw_model(const VehicleParams& v, double theta_bar, Eigen::Matrix4d* A,
                       Eigen::Matrix<double, 4, 2>* B) {
  const Inertias I = inertias(v);
  const double T = v.mass * kGravity / std::cos(theta_bar);  // eq. 13
  A->setZero();
  (*A)(0, 1) = 1.0;
  (*A)(1, 2) = T * v.contact_distance / I.contact_yaw;
  (*A)(2, 3) = 1.0;
  B->setZero();
  (*B)(1, 0) = -std::sin(theta_bar) / I.contact_yaw;
  (*B)(1, 1) = std::cos(theta_bar) / I.contact_yaw;
  (*B)(3, 0) = 1.0 / I.roll;
}

ContactYawDesign design_contact_yaw(const VehicleParams& v, const DesignInputs& in) {
  ContactYawDesign d;
  d.theta_bar = design_pitch(v, in.force_lo, in.force_hi);
  d.thrust = v.mass * kGravity / std::cos(d.theta_bar);
  if (in.model == "report") {
    contact_yaw_model(v, d.theta_bar, &d.A, &d.B);
    d.model_source = "derived from the vehicle";
  } else {
    const PlantModule* p = find_plant(in.model);
    if (!p || !p->contact_yaw_linearisation) {
      d.status = RiccatiStatus::bad_input;
      d.message = "no registered plant '" + in.model + "' offers a contact-yaw linearisation";
      return d;
    }
    p->contact_yaw_linearisation(v, d.theta_bar, &d.A, &d.B);
    d.model_source = "derived from the vehicle, linearised " + in.model + " model";
  }
  if (in.A || in.B) {
    if (in.A) d.A = *in.A;
    if (in.B) d.B = *in.B;
    d.model_source = in.A && in.B ? "given A and B" : (in.A ? "given A, derived B" : "derived A, given B");
  }
  d.Q = in.Q;
  d.R = in.R;
  if (d.A.col(0).norm() > 1e-12 * d.A.norm()) {
    d.status = RiccatiStatus::bad_input;
    d.message = "the first column of A must be zero (contact yaw is the integral of its rate, eq. 17); "
                "the setpoint scaling N of eq. 25 relies on it";
    return d;
  }
  const RiccatiResult r = lqr(d.A, d.B, d.Q, d.R);
  d.status = r.status;
  d.message = r.message;
  if (!r.ok()) return d;
  d.K = r.K;
  d.N.setZero();
  d.N(0, 0) = d.K(0, 0);  // eq. 25
  d.N(1, 1) = d.K(1, 0);
  d.closed_loop_poles = r.closed_loop_poles;
  d.riccati_residual = r.residual;
  return d;
}

}  // namespace wallpush
