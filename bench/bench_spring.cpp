// bench/bench_spring.cpp: plant steps per second of the spring plant (sim2d) with the contact
// controller in the loop (50 Hz, 1 ms step, 7.27 N push, no output), beside a bare Box2D world
// with the same bodies (vehicle 1.4 kg, end-effector 0.033 kg circle, static wall box), the same
// wheel joint and contact, the same iteration counts, stepped the same way (a force and a torque
// on the vehicle each step, world.Step(1 ms)). Both as items_per_second (= steps/s); the goal is
// spring >= 0.7 x bare.
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>

#include "wallpush/run.hpp"
#include "wallpush/sim2d/spring_plant.hpp"

namespace {

using namespace wallpush;

void BM_SpringPlantWithController(benchmark::State& st) {
  Scenario s;
  s.plant = "spring2d";
  s.duration = 10.0;
  s.setpoints.force = Schedule(7.27);
  s.initial[kPitch] = pitch_for_force(s.vehicle, 7.27);
  s.controller.model = s.vehicle;
  s.output.rate = 0;
  resolve_gains(s);
  std::int64_t steps = 0;
  for (auto _ : st) {
    const RunSummary r = sim2d::run_spring2d(s, nullptr);
    benchmark::DoNotOptimize(r.max_abs_contact_yaw);
    steps += r.steps;
  }
  st.SetItemsProcessed(steps);
}

void BM_BareBox2dWorld(benchmark::State& st) {
  const sim2d::Spring2dConfig cfg;
  const VehicleParams v;
  std::int64_t steps = 0;
  for (auto _ : st) {
    b2World world(b2Vec2(0, 0));
    world.SetAllowSleeping(false);
    world.SetContinuousPhysics(false);
    b2BodyDef wd;
    b2Body* wall = world.CreateBody(&wd);
    b2PolygonShape box;
    box.SetAsBox(0.5f, 50.0f, b2Vec2(static_cast<float>(sim2d::kEndEffectorRadius) + 0.005f + 0.5f, 0.0f), 0.0f);
    wall->CreateFixture(&box, 0.0f);
    b2BodyDef vd;
    vd.type = b2_dynamicBody;
    vd.position.Set(-0.5f, 0.0f);
    b2Body* vehicle = world.CreateBody(&vd);
    b2MassData vm{1.4f, b2Vec2(0, 0), 0.056f};
    vehicle->SetMassData(&vm);
    b2BodyDef ed;
    ed.type = b2_dynamicBody;
    ed.fixedRotation = true;
    b2Body* ee = world.CreateBody(&ed);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(sim2d::kEndEffectorRadius);
    b2FixtureDef ef;
    ef.shape = &circle;
    ef.friction = 0.8f;
    ee->CreateFixture(&ef);
    b2MassData em{static_cast<float>(v.end_effector_mass), b2Vec2(0, 0), 0.0f};
    ee->SetMassData(&em);
    b2WheelJointDef jd;
    jd.bodyA = vehicle;
    jd.bodyB = ee;
    jd.localAnchorA.Set(static_cast<float>(v.contact_distance), 0.0f);
    jd.stiffness = static_cast<float>(cfg.stiffness);
    jd.damping = static_cast<float>(cfg.damping);
    world.CreateJoint(&jd);
    for (int k = 0; k < 10000; ++k) {
      vehicle->ApplyForceToCenter(b2Vec2(7.27f, 0.0f), true);
      vehicle->ApplyTorque(0.0f, true);
      world.Step(1e-3f, cfg.velocity_iterations, cfg.position_iterations);
    }
    benchmark::DoNotOptimize(ee->GetPosition());
    steps += 10000;
  }
  st.SetItemsProcessed(steps);
}

}  // namespace

BENCHMARK(BM_SpringPlantWithController)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareBox2dWorld)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
