// tests/example/hello_wall.cpp: the smallest use of wallpush as a library, and a test.
// A user's own controller (here: the report's contact-yaw LQR plus an integral on contact
// yaw) implements wallpush::Controller and runs on the rigid plant through wallpush::simulate.
// Built against an installed wallpush with find_package(wallpush); exits 0 when the vehicle
// holds 5 N against the wall and reaches a 0.1 rad contact-yaw setpoint (the last measured
// contact yaw within 0.01 rad of it).
#include <wallpush/design.hpp>
#include <wallpush/rigid_plant.hpp>
#include <wallpush/simulation.hpp>

#include <cmath>
#include <cstdio>

/// Contact-yaw LQR (eq. 19) with integral action, pitch PD (eq. 27), thrust feed-forward.
class MyController : public wallpush::Controller {
 public:
  MyController(const wallpush::VehicleParams& v, const wallpush::ContactYawDesign& d) : v_(v), d_(d) {}
  std::string name() const override { return "hello-wall"; }
  double period() const override { return 0.02; }  // 50 Hz
  void reset() override { integral_ = 0; }
  wallpush::Command update(double, const wallpush::Measurement& y, const wallpush::Setpoints& sp) override {
    last_contact_yaw_ = y.contact_yaw;
    integral_ += (sp.contact_yaw - y.contact_yaw) * period();
    const Eigen::Vector4d x(y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate);
    const Eigen::Vector2d tau = d_.N * Eigen::Vector2d(sp.contact_yaw, sp.contact_yaw) - d_.K * x;
    wallpush::Command u;
    u.torque_roll = tau[0] + 0.2 * integral_;
    u.torque_yaw = tau[1];
    u.torque_pitch = 12.9 * (wallpush::pitch_for_force(v_, sp.force) - y.pitch) - 2.0 * y.pitch_rate;
    u.thrust = v_.mass * wallpush::kGravity / (std::cos(y.pitch) * std::cos(y.roll));
    return u;
  }
  /// The contact yaw of the last measurement, rad.
  double last_contact_yaw() const { return last_contact_yaw_; }

 private:
  wallpush::VehicleParams v_;
  wallpush::ContactYawDesign d_;
  double integral_ = 0, last_contact_yaw_ = 0;
};

int main() {
  const wallpush::VehicleParams v;  // the report's quadrotor
  const auto design = wallpush::design_contact_yaw(v, wallpush::DesignInputs{});
  if (!design.ok()) return std::printf("design failed: %s\n", design.message.c_str()), 1;
  const wallpush::RigidPlant plant(v, wallpush::Integrator::rk4);
  MyController c(v, design);
  wallpush::SetpointSchedules sp;
  sp.force = wallpush::Schedule(5.0);
  sp.contact_yaw = wallpush::Schedule({{0, 0}, {1, 0}, {1, 0.1}});
  wallpush::RigidState x0 = wallpush::RigidState::Zero();
  x0[wallpush::kPitch] = wallpush::pitch_for_force(v, 5.0);
  const wallpush::Mixer mixer(v, true);
  wallpush::DisturbanceSource noise({1, 1, 1, 1}, 7);  // rad/s^2 per sample, seed 7
  wallpush::LoopConfig cfg;
  cfg.duration = 8;
  const auto r = wallpush::simulate(plant, x0, c, mixer, sp, noise, cfg);
  const double final_yaw = c.last_contact_yaw(), setpoint = sp.contact_yaw(cfg.duration);
  std::printf("hello wall: stable %d, force %.3f N, settling %.3f s, final contact yaw %.4f rad (setpoint %.4f)\n",
              r.stable, r.force_mean, r.settling_time_contact_yaw.value_or(-1), final_yaw, setpoint);
  const bool ok = r.stable && std::abs(r.force_mean - 5.0) < 0.2 && r.max_abs_contact_yaw < 0.13 &&
                  std::abs(final_yaw - 0.1) < 0.01;
  return ok ? 0 : 1;
}
