// bench/validation_tables.cpp: prints the measurement tables of docs/results.md, "What the
// report's model misses", as Markdown: the contact-yaw step on the rigid and the multibody plant,
// the contact-yaw loop's slowest poles, the whole loop's contact-pitch poles with the simulated
// releases and the force where the upright equilibrium turns unstable, and the exact design on
// the exact plant. The rows come from tests/multibody/validation_rows.hpp, the same computation
// the multibody suite asserts on (MultibodyPlant.WhatTheReportsModelMisses and the
// MultibodyLinear tests), so the rows printed here are the ones the tests check.
// Not a benchmark and not a ctest test: `BUILD_DIR/bench/validation_tables` (bench/README.md).
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "validation_rows.hpp"
#include "wallpush/modules/modules.hpp"

namespace {

using namespace wallpush;

void yaw_step_table() {
  std::printf("### The contact-yaw step, rigid against multibody\n\n"
              "0.08 rad at 0.4 s, the report's gains, motors unlimited, RK4 1 ms, 6 s "
              "(MultibodyPlant.WhatTheReportsModelMisses).\n\n");
  std::printf("| force (N) | contact-yaw peak, rigid / multibody (rad) | lateral force peak, rigid / multibody (N) | "
              "settling (2 %%), rigid / multibody (s) |\n|---|---|---|---|\n");
  for (double F : test::kYawStepForces) {
    const test::YawStepRow row = test::yaw_step_row(F);
    const test::StepRun &r = row.rigid, &m = row.multibody;
    std::printf("| %.0f | %.4f / %.4f | %.3f / %.3f | %s / %s |\n", F, test::peak(r.yaw), test::peak(m.yaw),
                test::peak(r.lateral, true), test::peak(m.lateral, true), test::settling_text(r.summary).c_str(),
                test::settling_text(m.summary).c_str());
  }
}

void yaw_pole_table(const VehicleParams& v, const ContactYawDesign& d) {
  std::printf("\n### The contact-yaw loop linearised\n\n"
              "The report's gains, continuous time, at each force's own pitch "
              "(MultibodyLinear.TheReportsGainsOnTheExactLinearisation).\n\n");
  std::printf("| force (N) | slowest closed-loop pole, eq. 17 (1/s) | exact (1/s) | damping of the slowest pair, eq. 17 / "
              "exact |\n|---|---|---|---|\n");
  for (double F : test::kYawStepForces) {
    const test::YawPoleRow row = test::yaw_pole_row(v, d, F);
    const auto r = row.eq17, e = row.exact;
    std::printf("| %.0f | %.3f %+.3fi | %.3f %+.3fi | %.2f / %.2f |\n", F, r.real(), std::abs(r.imag()), e.real(),
                std::abs(e.imag()), test::damping(r), test::damping(e));
  }
}

void contact_pitch_table(const VehicleParams& v, const ContactYawDesign& d) {
  std::printf("\n### Contact pitch, the whole loop\n\n"
              "Linearised on all eight coordinates, and a release from 0.05 rad simulated on the exact plant, "
              "noise-free, 50 Hz (MultibodyLinear.ClosedLoopContactPitchLosesStiffnessAndGoesUnstableNear27N).\n\n");
  std::printf("| force (N) | slowest contact-pitch pole, report's model (1/s) | exact (1/s) | simulated on the exact plant |\n"
              "|---|---|---|---|\n");
  const ContactLaw law = test::contact_law_of_design(v, d);
  for (double F : test::kContactPitchForces) {
    const test::ContactPitchRow row = test::contact_pitch_row(v, d, law, F);
    char sim[96];
    switch (test::release_of(row)) {
      case test::Release::vanished: std::snprintf(sim, sizeof sim, "below 1e-10 rad by 8 s"); break;
      case test::Release::decays: std::snprintf(sim, sizeof sim, "decays at %.3f 1/s", test::release_rate(row)); break;
      case test::Release::tilted:
        std::snprintf(sim, sizeof sim, "Theta %.4f rad at 10 s (%.4f at 8 s)", row.theta10, row.theta8);
        break;
    }
    if (!row.stable) std::snprintf(sim, sizeof sim, "unstable");
    std::printf("| %.0f | %.3f %+.3fi | %.3f %+.3fi | %s |\n", F, row.report.real(), std::abs(row.report.imag()),
                row.exact.real(), std::abs(row.exact.imag()), sim);
  }
  std::printf("\nupright contact-pitch equilibrium unstable above %.3f N (exact plant, report's gains)\n",
              test::contact_pitch_crossing(v, law));
}

void design_table() {
  std::printf("\n### Designing on the exact model\n\n"
              "The same step on the exact plant, gains designed on the report's model and on the exact one, "
              "the same Q, R and pitch (MultibodyLinear.TheExactDesignOvershootsLessOnTheExactPlant).\n\n");
  std::printf("| force (N) | contact-yaw peak, report / exact design (rad) | lateral force peak (N) | settling (s) |\n"
              "|---|---|---|---|\n");
  for (double F : test::kDesignForces) {
    const test::DesignStep r = test::step_on_exact_plant(F, "report"), e = test::step_on_exact_plant(F, "multibody");
    std::printf("| %.0f | %.4f / %.4f | %.3f / %.3f | %.2f / %.2f |%s\n", F, r.figures[0], e.figures[0], r.figures[1],
                e.figures[1], r.figures[2], e.figures[2], r.stable && e.stable ? "" : " (a run was unstable)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    std::fprintf(stderr, "usage: %s (no arguments): prints the tables of docs/results.md, \"What the report's "
                 "model misses\"\n", argv[0]);
    return 2;
  }
  try {
    wallpush::modules::register_modules();
    const wallpush::VehicleParams v;
    const wallpush::ContactYawDesign d = wallpush::design_contact_yaw(v, wallpush::DesignInputs{});
    if (!d.ok()) {
      std::fprintf(stderr, "validation_tables: the report's design failed\n");
      return 1;
    }
    std::printf("## What the report's model misses: the tables of docs/results.md\n\n");
    yaw_step_table();
    yaw_pole_table(v, d);
    contact_pitch_table(v, d);
    design_table();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "validation_tables: %s\n", e.what());
    return 1;
  }
  return 0;
}
