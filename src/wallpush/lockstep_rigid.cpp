// wallpush/lockstep_rigid.cpp: the rigid plant's lock-step kernel (lockstep_batch.hpp on the
// report's model, rigid_model.hpp, instantiated on this file's Lane), compiled for the
// instruction set WALLPUSH_KERNEL_ARCH (rigid_lockstep in lockstep.cpp calls it). Plain-data
// headers only: no library type is instantiated here.
#include "wallpush/detail/lockstep_batch.hpp"
#include "wallpush/rigid_model.hpp"

namespace wallpush::kernel {

namespace {

/// The report's model as the batch loop reads it (RigidIndex order).
struct RigidKernelModel {
  static constexpr int kStateSize = kRigidStateSize;
  RigidCoefficients<Lane> cl;

  template <class X, class Out>
  void derivative(const X& x, Lane T, Lane tr, Lane tp, Lane ty, const Lane w[4], Out&& out) const {
    rigid_derivative<Lane>(x, T, tr, tp, ty, w, cl, out);
  }
  /// RigidPlant::measure's fields that the contact law reads (kLawInputs order).
  template <class X>
  void measure(const X& x, Lane y[kLawInputs]) const {
    Lane p[3], v[3];
    rigid_com_state<Lane>(x, cl.contact_distance, p, v);
    y[0] = x[kContactYaw], y[1] = x[kContactYawRate], y[2] = x[kRoll], y[3] = x[kRollRate];
    y[4] = x[kPitch], y[5] = x[kPitchRate], y[6] = p[2], y[7] = v[2];
  }
  template <class X>
  Lane wall_normal(const X& x, Lane T, Lane tr, Lane tp, Lane ty) const {
    const auto a = rigid_accelerations<Lane>(x[kRoll], x[kPitch], x[kContactPitch], T, tr, tp, ty, cl);
    Lane f[3];
    rigid_wall_force<Lane>(x[kContactYaw], x[kContactYawRate], a.contact_yaw, x[kContactPitch], x[kContactPitchRate],
                           a.contact_pitch, x[kRoll], x[kPitch], T, cl, f);
    return f[0];
  }
  /// RigidPlant::angles: straight from the state.
  template <class X>
  void angles(const X& x, Lane a[4]) const {
    a[0] = x[kContactYaw], a[1] = x[kContactPitch], a[2] = x[kRoll], a[3] = x[kPitch];
  }
};

}  // namespace

bool cpu_supported() {
#if defined(__x86_64__) && defined(WALLPUSH_KERNEL_AVX512)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
#elif defined(__x86_64__) && defined(WALLPUSH_KERNEL_AVX2)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return true;
#endif
}

void rigid_batch(const BatchParams& p, const RigidCoefficients<double>& c, const std::uint64_t* seeds,
                 LaneResult* out) {
  const RigidKernelModel model{
      {c.mass, c.contact_distance, c.gravity, c.inertia_roll, c.inertia_pitch, c.inertia_contact_yaw, c.inertia_contact_pitch}};
  run_batch(p, model, seeds, out);
}

}  // namespace wallpush::kernel
