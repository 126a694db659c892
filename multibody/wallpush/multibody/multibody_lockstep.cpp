// wallpush/multibody/multibody_lockstep.cpp: the multibody plant's lock-step kernel: the batch
// loop (wallpush/detail/lockstep_batch.hpp) on Kane's equations (multibody_model.hpp, M1-M14) and the
// Euler angles (M10, M11), instantiated on the kernel's Lane and vectorised over the lanes;
// compiled for WALLPUSH_KERNEL_ARCH. Plain-data headers only. multibody_lockstep in
// multibody_plant.cpp calls it.
#include "wallpush/multibody/multibody_lockstep.hpp"

#include "wallpush/detail/lockstep_batch.hpp"

namespace wallpush::multibody {

namespace {

using kernel::Lane;

/// The multibody model as the batch loop reads it (MultibodyIndex order): the templates that
/// MultibodyPlant's step, measure, wall_force and angles evaluate on doubles.
struct MultibodyKernelModel {
  static constexpr int kStateSize = kMultibodyStateSize;
  static constexpr bool kReusesAngles = true;
  MultibodyCoefficients<Lane> cl;
  /// The sines and cosines of Theta, rho and s of each lane's current state, from angles().
  mutable double sines[6][kernel::kWidth];

  template <class X, class Out>
  void derivative(const X& x, Lane T, Lane tr, Lane tp, Lane ty, const Lane w[4], Out&& out) const {
    multibody_derivative<Lane>(x, T, tr, tp, ty, w, cl, out);
  }
  /// The derivative at the lane's current state, with the sines angles() computed of it.
  template <class Out>
  void derivative_at_state(const kernel::LaneView& x, Lane T, Lane tr, Lane tp, Lane ty, const Lane w[4],
                           Out&& out) const {
    const int j = x.j;
    const MultibodyAngleSines<Lane> sn{sines[0][j], sines[1][j], sines[2][j], sines[3][j], sines[4][j], sines[5][j]};
    multibody_derivative<Lane>(x, sn, T, tr, tp, ty, w, cl, out);
  }
  /// MultibodyPlant::measure's fields that the contact law reads (kLawInputs order).
  template <class X>
  void measure(const X& x, Lane y[kernel::kLawInputs]) const {
    const auto e = multibody_law_inputs<Lane>(x, cl.contact_distance);
    y[0] = x[kPsi], y[1] = x[kPsiRate], y[2] = e.roll, y[3] = e.roll_rate;
    y[4] = e.pitch, y[5] = e.pitch_rate, y[6] = e.z, y[7] = e.vz;
  }
  /// MultibodyPlant::wall_force's normal component, N.
  template <class X>
  Lane wall_normal(const X& x, Lane T, Lane tr, Lane tp, Lane ty) const {
    const auto k = multibody_kinematics<Lane>(x, cl.contact_distance);
    const auto a = multibody_accelerations<Lane>(x, T, tr, tp, ty, cl, k);
    return multibody_wall_force(T, cl, k, a)[0];
  }
  /// MultibodyPlant::angles: contact yaw and pitch, the Euler roll and pitch (M10).
  void angles(const kernel::LaneView& x, Lane a[4]) const {
    const MultibodyAngleSines<Lane> sn = multibody_angle_sines<Lane>(x);
    const int j = x.j;
    sines[0][j] = sn.sT.v, sines[1][j] = sn.cT.v, sines[2][j] = sn.sR.v, sines[3][j] = sn.cR.v;
    sines[4][j] = sn.sS.v, sines[5][j] = sn.cS.v;
    a[0] = x[kPsi], a[1] = x[kTheta];
    euler_roll_pitch<Lane>(sn, a[2], a[3]);
  }
};

}  // namespace

void multibody_batch(const kernel::BatchParams& p, const MultibodyCoefficients<double>& c, const std::uint64_t* seeds,
                     kernel::LaneResult* out) {
  const MultibodyKernelModel model{{c.mass, c.contact_distance, c.gravity, c.inertia_roll, c.inertia_pitch, c.inertia_yaw},
                                   {}};
  kernel::run_batch(p, model, seeds, out);
}

}  // namespace wallpush::multibody
