// tests/multibody/mujoco_mechanism.cpp: the MuJoCo 2.2 reference of the wall-push mechanism
// (see mujoco_mechanism.hpp): the MJCF written in code, loaded through a virtual file system,
// stepped with RK4; SI units throughout.
#include "mujoco_mechanism.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace wallpush::test {

namespace {

/// The disturbance of the step being taken (rad/s^2 per coordinate), read by the passive-force
/// callback; null outside MujocoMechanism::step (single-threaded tests).
const double* stage_w = nullptr;

/// mjcb_passive: qfrc_passive += M(q) w at the current stage.
void add_disturbance(const mjModel* m, mjData* d) {
  if (!stage_w) return;
  mjtNum f[4];
  mj_mulM(m, d, f, stage_w);
  for (int i = 0; i < 4; ++i) d->qfrc_passive[i] += f[i];
}

/// Shortest text that reads back as the same double.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Lowering of I_yaw so that I_roll + I_pitch >= I_yaw survives rounding, kg m^2.
constexpr double kYawInertiaMargin = 1e-12;

/// The MJCF of the mechanism for parameters p.
std::string mechanism_xml(const MechanismParams& p) {
  const double iyaw = p.I_yaw - kYawInertiaMargin;
  std::string x;
  x += "<mujoco model=\"wallpush_mechanism\">\n";
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\"/>\n";
  x += "  <option timestep=\"" + num(p.h) + "\" gravity=\"0 0 -9.81\" integrator=\"RK4\">\n";
  x += "    <flag contact=\"disable\" constraint=\"disable\"/>\n";
  x += "  </option>\n";
  x += "  <worldbody>\n";
  // One body, four hinges, applied in order in the body's moving frame (MuJoCo: each hinge turns
  // the body about its anchor, xquat = xquat * q_hinge). The body's origin, the centre of mass,
  // is at (-r, 0, 0) at q = 0; Psi, Theta, rho turn about the contact point, at (r, 0, 0) in the
  // body frame; s about the centre of mass. Pose: Rz(Psi) Ry(Theta) Rx(rho) Trans(-r, 0, 0) Ry(s),
  // i.e. p = R_arm (-r, 0, 0) and R = R_arm Ry(s): the massless arm, without a body for it.
  x += "    <body name=\"vehicle\" pos=\"" + num(-p.r) + " 0 0\">\n";
  x += "      <joint name=\"Psi\" type=\"hinge\" pos=\"" + num(p.r) + " 0 0\" axis=\"0 0 1\"/>\n";
  x += "      <joint name=\"Theta\" type=\"hinge\" pos=\"" + num(p.r) + " 0 0\" axis=\"0 1 0\"/>\n";
  x += "      <joint name=\"rho\" type=\"hinge\" pos=\"" + num(p.r) + " 0 0\" axis=\"1 0 0\"/>\n";
  x += "      <joint name=\"s\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 1 0\"/>\n";
  x += "      <inertial pos=\"0 0 0\" mass=\"" + num(p.mass) + "\" diaginertia=\"" + num(p.I_roll) + " " +
       num(p.I_pitch) + " " + num(iyaw) + "\"/>\n";
  x += "      <site name=\"com\" pos=\"0 0 0\"/>\n";
  x += "    </body>\n";
  x += "  </worldbody>\n";
  x += "  <actuator>\n";
  x += "    <general name=\"thrust\" site=\"com\" gear=\"0 0 1 0 0 0\" ctrllimited=\"false\"/>\n";
  x += "    <general name=\"tau_x\" site=\"com\" gear=\"0 0 0 1 0 0\" ctrllimited=\"false\"/>\n";
  x += "    <general name=\"tau_y\" site=\"com\" gear=\"0 0 0 0 1 0\" ctrllimited=\"false\"/>\n";
  x += "    <general name=\"tau_z\" site=\"com\" gear=\"0 0 0 0 0 1\" ctrllimited=\"false\"/>\n";
  x += "  </actuator>\n";
  x += "</mujoco>\n";
  return x;
}

/// Compiles the XML text through a virtual file system; throws with MuJoCo's message.
mjModel* load_from_string(const std::string& xml) {
  const char* name = "wallpush_mechanism.xml";
  auto vfs = std::make_unique<mjVFS>();  // large (about 2 MB): on the heap
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the virtual XML file");
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  if (i < 0) throw std::runtime_error("MuJoCo: virtual XML file not found");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return m;
}

}  // namespace

MujocoMechanism::MujocoMechanism(const MechanismParams& p) : mass_(p.mass) {
  mjcb_passive = add_disturbance;
  m_ = load_from_string(mechanism_xml(p));
  if (m_->nq != 4 || m_->nv != 4 || m_->nu != 4) {
    mj_deleteModel(m_);
    throw std::runtime_error("MuJoCo: unexpected model dimensions");
  }
  vehicle_ = mj_name2id(m_, mjOBJ_BODY, "vehicle");
  d_ = mj_makeData(m_);
  scratch_ = mj_makeData(m_);
  if (vehicle_ < 0 || d_ == nullptr || scratch_ == nullptr) {
    if (scratch_ != nullptr) mj_deleteData(scratch_);
    if (d_ != nullptr) mj_deleteData(d_);
    mj_deleteModel(m_);
    throw std::runtime_error("MuJoCo: cannot make the data");
  }
  mj_forward(m_, d_);
}

MujocoMechanism::~MujocoMechanism() {
  mj_deleteData(scratch_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoMechanism::set_state(const std::array<double, 4>& q, const std::array<double, 4>& qdot) {
  for (int i = 0; i < 4; ++i) {
    d_->qpos[i] = q[i];
    d_->qvel[i] = qdot[i];
    d_->qfrc_applied[i] = 0.0;
  }
  mj_forward(m_, d_);
}

void MujocoMechanism::step(double thrust, const std::array<double, 3>& tau_body, const std::array<double, 4>& w) {
  // The disturbance accelerates each coordinate by w at every RK4 stage (the plant's eq. M8):
  // the passive-force callback adds M(q_stage) w, with qM of that stage (computed before the
  // passive forces). qfrc_applied stays zero.
  stage_w = w.data();
  d_->ctrl[0] = thrust;
  d_->ctrl[1] = tau_body[0];
  d_->ctrl[2] = tau_body[1];
  d_->ctrl[3] = tau_body[2];
  mj_step(m_, d_);
  stage_w = nullptr;
  // RK4 leaves the derived quantities (xpos, xmat, cvel, qM) of its last stage: recompute them
  // at the new state.
  mj_forward(m_, d_);
}

std::array<double, 4> MujocoMechanism::q() const {
  return {d_->qpos[0], d_->qpos[1], d_->qpos[2], d_->qpos[3]};
}

std::array<double, 4> MujocoMechanism::qdot() const {
  return {d_->qvel[0], d_->qvel[1], d_->qvel[2], d_->qvel[3]};
}

double MujocoMechanism::time() const { return d_->time; }

std::array<double, 3> MujocoMechanism::com_position() const {
  const mjtNum* x = d_->xipos + 3 * vehicle_;
  return {x[0], x[1], x[2]};
}

std::array<double, 9> MujocoMechanism::orientation() const {
  std::array<double, 9> R{};
  std::copy(d_->xmat + 9 * vehicle_, d_->xmat + 9 * vehicle_ + 9, R.begin());
  return R;
}

std::array<double, 3> MujocoMechanism::zyx_euler() const {
  const mjtNum* R = d_->xmat + 9 * vehicle_;  // row-major
  const double roll = std::atan2(R[7], R[8]);
  const double pitch = std::atan2(-R[6], std::hypot(R[7], R[8]));
  const double yaw = std::atan2(R[3], R[0]);
  return {roll, pitch, yaw};
}

std::array<double, 3> MujocoMechanism::body_angular_velocity() const {
  mjtNum v[6];  // [angular; linear], body frame
  mj_objectVelocity(m_, d_, mjOBJ_BODY, vehicle_, v, 1);
  return {v[0], v[1], v[2]};
}

std::array<double, 3> MujocoMechanism::wall_force(double thrust, const std::array<double, 3>& tau_body) const {
  mjData* s = scratch_;
  s->time = d_->time;
  for (int i = 0; i < 4; ++i) {
    s->qpos[i] = d_->qpos[i];
    s->qvel[i] = d_->qvel[i];
    s->qfrc_applied[i] = 0.0;
  }
  s->ctrl[0] = thrust;
  s->ctrl[1] = tau_body[0];
  s->ctrl[2] = tau_body[1];
  s->ctrl[3] = tau_body[2];
  mj_forward(m_, s);
  mj_rnePostConstraint(m_, s);
  mjtNum a[6];  // [angular; linear] at the centre of mass, world orientation; linear = a_com - g
  mj_objectAcceleration(m_, s, mjOBJ_BODY, vehicle_, a, 0);
  const mjtNum* R = s->xmat + 9 * vehicle_;
  const double zb[3] = {R[2], R[5], R[8]};  // body z in W
  std::array<double, 3> f{};
  for (int k = 0; k < 3; ++k) f[k] = thrust * zb[k] - mass_ * a[3 + k];
  return f;
}

}  // namespace wallpush::test
