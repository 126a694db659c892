// tests/multibody/validation_rows.hpp: the rows of docs/results.md's "What the report's model
// misses" (the contact-yaw step on both plants, the contact-yaw and contact-pitch poles under the
// report's gains, the exact design on the exact plant), computed once: the multibody suite asserts
// on them, bench/validation_tables prints them.
// It lives beside the tests that hold the claims and needs only the libraries, so bench/ may read
// it while the suites never include anything of bench/.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <ceres/jet.h>

#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/multibody/multibody_linear.hpp"
#include "wallpush/multibody/multibody_plant.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_model.hpp"
#include "wallpush/scenario.hpp"

#ifndef WALLPUSH_SCENARIOS
#error "WALLPUSH_SCENARIOS (the shipped scenarios' folder) must be defined"
#endif

namespace wallpush::test {

/// The forces (N) of the contact-yaw step and contact-yaw pole tables, of the contact-pitch
/// table, and of the exact design's comparison.
inline constexpr std::array<double, 8> kYawStepForces{2.0, 6.0, 10.0, 15.0, 20.0, 24.0, 28.0, 31.0};
inline constexpr std::array<double, 9> kContactPitchForces{2.0, 6.0, 10.0, 15.0, 20.0, 24.0, 26.0, 28.0, 31.0};
inline constexpr std::array<double, 3> kDesignForces{6.0, 15.0, 24.0};

/// A scenario run (report-step-response with the 0.08 rad contact-yaw step at 0.4 s, RK4, rows
/// at 1 kHz, and `sets`): its contact yaw and lateral force, one value per ms, and its summary.
struct StepRun {
  std::vector<double> yaw, lateral;
  RunSummary summary;
};
inline StepRun step_run(const std::vector<std::string>& sets, double duration = 4.0) {
  struct Rows : SampleSink {
    std::size_t yaw = 0, lateral = 0;
    StepRun* out = nullptr;
    void columns(const std::vector<std::string>& names) override {
      yaw = std::find(names.begin(), names.end(), "contact_yaw") - names.begin();
      lateral = std::find(names.begin(), names.end(), "force_lateral") - names.begin();
    }
    void row(std::span<const double> v) override {
      out->yaw.push_back(v[yaw]);
      out->lateral.push_back(v[lateral]);
    }
  } rows;
  StepRun r;
  rows.out = &r;
  std::vector<std::string> all{"integrator=rk4", "duration=" + std::to_string(duration), "output.rate=1000",
                               "setpoints.contact_yaw=[[0, 0], [0.4, 0], [0.4, 0.08]]"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario s = load_scenario(std::string(WALLPUSH_SCENARIOS) + "/report-step-response.yaml", all);
  r.summary = run_on_plant(s, &rows);
  return r;
}

inline double peak(const std::vector<double>& v, bool absolute = false) {
  double m = 0;
  for (double x : v) m = std::max(m, absolute ? std::abs(x) : x);
  return m;
}

/// One force of the contact-yaw step table: the 0.08 rad step for 6 s, no motor limits, under
/// the report's gains, on the rigid plant (the report's model) and on the multibody plant.
struct YawStepRow {
  double force;
  StepRun rigid, multibody;
};
inline YawStepRow yaw_step_row(double force) {
  const auto f = "setpoints.force=" + std::to_string(force);
  return {force, step_run({f, "plant=rigid"}, 6.0), step_run({f, "plant=multibody"}, 6.0)};
}

/// A settling time as the table prints it: its first four characters, "> 5.6" when it did not settle.
inline std::string settling_text(const RunSummary& s) {
  return s.settling_time_contact_yaw ? std::to_string(*s.settling_time_contact_yaw).substr(0, 4) : std::string("> 5.6");
}

/// The 0.08 rad step at `force` on the multibody plant, with the gains designed on `model`:
/// figures = peak contact yaw, peak |lateral force| and 2 % settling (99 when it did not settle).
struct DesignStep {
  std::array<double, 3> figures;
  bool stable;
};
inline DesignStep step_on_exact_plant(double force, const std::string& model) {
  struct Rows : SampleSink {
    std::size_t yaw = 0, lat = 0;
    double peak_yaw = 0, peak_lat = 0;
    void columns(const std::vector<std::string>& n) override {
      yaw = std::find(n.begin(), n.end(), "contact_yaw") - n.begin();
      lat = std::find(n.begin(), n.end(), "force_lateral") - n.begin();
    }
    void row(std::span<const double> v) override {
      peak_yaw = std::max(peak_yaw, v[yaw]);
      peak_lat = std::max(peak_lat, std::abs(v[lat]));
    }
  } rows;
  const Scenario s = load_scenario(std::string(WALLPUSH_SCENARIOS) + "/report-step-response.yaml",
                                   {"plant=multibody", "integrator=rk4", "duration=6", "output.rate=1000",
                                    "setpoints.contact_yaw=[[0, 0], [0.4, 0], [0.4, 0.08]]",
                                    "setpoints.force=" + std::to_string(force), "controller.lqr.model=" + model});
  const RunSummary r = run_on_plant(s, &rows);
  return {{rows.peak_yaw, rows.peak_lat, r.settling_time_contact_yaw.value_or(99)}, r.stable};
}

/// The eigenvalue of largest real part.
inline std::complex<double> slowest(const Eigen::Vector4cd& ev) {
  std::complex<double> s = ev[0];
  for (int i = 1; i < 4; ++i)
    if (ev[i].real() > s.real()) s = ev[i];
  return s;
}

/// The damping ratio of a pole.
inline double damping(std::complex<double> s) { return -s.real() / std::abs(s); }

/// One force of the contact-yaw pole table: the contact-yaw loop closed with the design `d`,
/// continuous time, linearised at the force's own pitch (eq. 11): the slowest pole on eq. 17 and
/// on the exact model.
struct YawPoleRow {
  double force;
  std::complex<double> eq17, exact;
};
inline YawPoleRow yaw_pole_row(const VehicleParams& v, const ContactYawDesign& d, double force) {
  const double th = pitch_for_force(v, force);
  const auto pole = [&](bool exact) {
    Eigen::Matrix4d A;
    Eigen::Matrix<double, 4, 2> B;
    if (exact)
      multibody::exact_contact_yaw_model(v, th, &A, &B);
    else
      contact_yaw_model(v, th, &A, &B);
    const Eigen::Matrix4d Acl = A - B * d.K;
    return slowest(Eigen::EigenSolver<Eigen::Matrix4d>(Acl).eigenvalues());
  };
  return {force, pole(false), pole(true)};
}

/// The contact law of the design `d` (its K and N, the default pitch and altitude gains).
inline ContactLaw contact_law_of_design(const VehicleParams& v, const ContactYawDesign& d) {
  ContactGains g;
  g.K = d.K;
  g.N = d.N;
  return contact_law_of(v, g);
}

/// The report's model closed by the same law at the same point (the rigid counterpart of L4):
/// A_cl = d/dx f_rigid(x, law(x)) at Psi = Theta = phi = 0, theta = theta_bar, rates zero.
inline Eigen::Matrix<double, 8, 8> rigid_closed_loop(const VehicleParams& v, const ContactLaw& law, double theta_bar) {
  using J8 = ceres::Jet<double, 8>;
  const RigidCoefficients<double> c = rigid_coefficients(v);
  const RigidCoefficients<J8> cj{J8(c.mass),
                                 J8(c.contact_distance),
                                 J8(c.gravity),
                                 J8(c.inertia_roll),
                                 J8(c.inertia_pitch),
                                 J8(c.inertia_contact_yaw),
                                 J8(c.inertia_contact_pitch)};
  std::array<J8, 8> x;
  for (int i = 0; i < 8; ++i) x[i] = J8(i == kPitch ? theta_bar : 0.0, i);
  J8 p[3], pv[3];
  rigid_com_state<J8>(x, cj.contact_distance, p, pv);
  const CommandOf<J8> u = contact_law<J8>(law, x[kContactYaw], x[kContactYawRate], x[kRoll], x[kRollRate], x[kPitch],
                                          x[kPitchRate], p[2], pv[2], J8(theta_bar), J8(0), J8(0));
  const J8 w[4] = {J8(0), J8(0), J8(0), J8(0)};
  Eigen::Matrix<double, 8, 8> A;
  rigid_derivative<J8>(x, u.thrust, u.torque_roll, u.torque_pitch, u.torque_yaw, w, cj, [&A](int i, const J8& d) {
    for (int j = 0; j < 8; ++j) A(i, j) = d.v[j];
  });
  return A;
}

/// The eigenvalues of the block of A on the coordinates `idx`.
inline Eigen::Vector4cd block_eigenvalues(const Eigen::Matrix<double, 8, 8>& A, const int (&idx)[4]) {
  Eigen::Matrix4d B;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) B(r, c) = A(idx[r], idx[c]);
  return Eigen::EigenSolver<Eigen::Matrix4d>(B).eigenvalues();
}

/// The whole loop's coordinates on the exact plant: lateral, longitudinal; the report model's
/// longitudinal ones.
inline constexpr int kLateral[4] = {multibody::kPsi, multibody::kPsiRate, multibody::kRho, multibody::kRhoRate};
inline constexpr int kLongitudinal[4] = {multibody::kTheta, multibody::kThetaRate, multibody::kServo,
                                         multibody::kServoRate};
inline constexpr int kRigidLongitudinal[4] = {kContactPitch, kContactPitchRate, kPitch, kPitchRate};

/// The slowest contact-pitch pole of the exact plant's whole loop (L4) at `force`.
inline std::complex<double> exact_contact_pitch_pole(const VehicleParams& v, const ContactLaw& law, double force) {
  return slowest(block_eigenvalues(multibody::multibody_closed_loop(v, law, pitch_for_force(v, force)), kLongitudinal));
}

/// One force of the contact-pitch table: the whole loop (L4) closed by the contact law of the
/// design, on the exact plant and on the report's model, and a release from Theta = 0.05 rad
/// simulated on the exact plant (noise-free, 50 Hz, 10 s).
struct ContactPitchRow {
  double force;
  double cross;                              ///< the largest entry of the blocks coupling lateral and longitudinal
  Eigen::Vector4cd lateral, lateral_design;  ///< the lateral block's eigenvalues and (L3)'s A - B K's, sorted
  std::complex<double> report, exact;        ///< the slowest contact-pitch pole, report's model and exact plant
  bool stable;                               ///< the simulated release stayed stable
  double theta8, theta10;                    ///< its contact pitch at 8 and 10 s (rad)
};
inline ContactPitchRow contact_pitch_row(const VehicleParams& v, const ContactYawDesign& d, const ContactLaw& law,
                                         double force) {
  ContactPitchRow row{};
  row.force = force;
  const double th = pitch_for_force(v, force);
  const Eigen::Matrix<double, 8, 8> A = multibody::multibody_closed_loop(v, law, th),
                                    Ar = rigid_closed_loop(v, law, th);
  for (int a : kLateral)
    for (int b : kLongitudinal) row.cross = std::max({row.cross, std::abs(A(a, b)), std::abs(A(b, a))});
  // The lateral block against the design's route (the 4x4 model of L3).
  Eigen::Matrix4d Ay;
  Eigen::Matrix<double, 4, 2> By;
  multibody::exact_contact_yaw_model(v, th, &Ay, &By);
  row.lateral = block_eigenvalues(A, kLateral);
  row.lateral_design = Eigen::EigenSolver<Eigen::Matrix4d>(Ay - By * d.K).eigenvalues();
  const auto key = [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  };
  std::sort(row.lateral.begin(), row.lateral.end(), key);
  std::sort(row.lateral_design.begin(), row.lateral_design.end(), key);
  // The contact-pitch modes.
  row.report = slowest(block_eigenvalues(Ar, kRigidLongitudinal));
  row.exact = slowest(block_eigenvalues(A, kLongitudinal));
  // The release: noise-free exact plant at `force`, from Theta = 0.05 rad.
  Scenario s;
  s.plant = "multibody";
  s.duration = 10.0;
  s.output.rate = 100;  // Hz: rows at 8 and 10 s
  s.setpoints.force = Schedule(force);
  s.initial[kContactPitch] = 0.05;
  s.initial[kPitch] = th;
  s.initial_pitch_given = true;
  resolve_gains(s);  // the report's design
  struct Probe : SampleSink {
    double t8 = 0, t10 = 0;
    void columns(const std::vector<std::string>&) override {}
    void row(std::span<const double> v) override {
      if (std::abs(v[0] - 8.0) < 1e-9) t8 = v[3];
      if (std::abs(v[0] - 10.0) < 1e-9) t10 = v[3];
    }
  } probe;
  row.stable = run_on_plant(s, &probe).stable;
  row.theta8 = probe.t8;
  row.theta10 = probe.t10;
  return row;
}

/// What the simulated release did: gone below 1e-10 rad by 8 s (as the exact pole predicts),
/// decaying (at release_rate), or not back to the upright equilibrium (the pole unstable).
enum class Release { vanished, decays, tilted };
inline Release release_of(const ContactPitchRow& r) {
  if (r.exact.real() < 0 && 0.05 * std::exp(8 * r.exact.real()) < 1e-10) return Release::vanished;
  return r.exact.real() < 0 ? Release::decays : Release::tilted;
}
/// The decay rate of |Theta| between 8 and 10 s (1/s), once the faster modes are gone.
inline double release_rate(const ContactPitchRow& r) {
  return std::log(std::abs(r.theta10) / std::abs(r.theta8)) / 2.0;
}

/// The force (N) above which the upright contact-pitch equilibrium of the exact plant is unstable
/// under `law`: bisection on the force between 24 and 31 N.
inline double contact_pitch_crossing(const VehicleParams& v, const ContactLaw& law) {
  double lo = 24, hi = 31;
  for (int it = 0; it < 40; ++it)
    (exact_contact_pitch_pole(v, law, 0.5 * (lo + hi)).real() < 0 ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

}  // namespace wallpush::test
