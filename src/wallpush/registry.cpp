// wallpush/registry.cpp: the module lists, with the core's own modules registered first.
#include "wallpush/registry.hpp"

#include "wallpush/baseline_controller.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush {

namespace {

struct Modules {
  std::deque<PlantModule> plants;
  std::deque<ControllerModule> controllers;
};

Modules& modules() {
  static Modules m = [] {
    Modules core;
    // The core knows no plant but its own.
    core.plants.push_back(rigid_plant_module());
    core.controllers.push_back(contact_controller_module());
    core.controllers.push_back(contact_rate_controller_module());
    core.controllers.push_back(baseline_controller_module());
    return core;
  }();
  return m;
}

template <class M>
const M* find(const std::deque<M>& list, const std::string& name) {
  for (const auto& m : list)
    if (m.name == name) return &m;
  return nullptr;
}

template <class M>
std::vector<std::string> names(const std::deque<M>& list) {
  std::vector<std::string> n;
  for (const auto& m : list) n.push_back(m.name);
  return n;
}

}  // namespace

void register_plant(PlantModule m) {
  if (m.name.empty() || !m.run) throw std::logic_error("register_plant: a plant needs a name and a run function");
  if (find(modules().plants, m.name)) throw std::logic_error("register_plant: plant '" + m.name + "' is already registered");
  modules().plants.push_back(std::move(m));
}

void register_controller(ControllerModule m) {
  if (m.name.empty() || !m.make)
    throw std::logic_error("register_controller: a controller needs a name and a make function");
  if (find(modules().controllers, m.name))
    throw std::logic_error("register_controller: controller '" + m.name + "' is already registered");
  modules().controllers.push_back(std::move(m));
}

const std::deque<PlantModule>& registered_plants() { return modules().plants; }
const std::deque<ControllerModule>& registered_controllers() { return modules().controllers; }
std::vector<std::string> plant_names() { return names(modules().plants); }

std::string plant_names_where(const std::function<bool(const PlantModule&)>& pred) {
  std::string s;
  for (const auto& p : modules().plants)
    if (pred(p)) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}
std::vector<std::string> controller_names() { return names(modules().controllers); }
const PlantModule* find_plant(const std::string& name) { return find(modules().plants, name); }
const ControllerModule* find_controller(const std::string& name) { return find(modules().controllers, name); }

const PlantModule& plant_of(const Scenario& s) {
  if (const PlantModule* p = find_plant(s.plant)) return *p;
  throw std::logic_error("plant '" + s.plant + "' is not registered in this program");
}

const ControllerModule& controller_of(const Scenario& s) {
  if (const ControllerModule* c = find_controller(s.controller.type)) return *c;
  throw std::logic_error("controller '" + s.controller.type + "' is not registered in this program");
}

std::vector<std::string> design_model_names() {
  std::vector<std::string> n{"report"};
  for (const auto& p : modules().plants)
    if (p.contact_yaw_linearisation && p.name != "rigid") n.push_back(p.name);
  return n;
}

RunSummary run_on_plant(const Scenario& s, SampleSink* sink, Controller* controller) {
  return plant_of(s).run(s, sink, controller);
}

}  // namespace wallpush
