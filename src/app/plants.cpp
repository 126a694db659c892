// app/plants.cpp: dispatch from `plant:` to the plant implementations.
#include "plants.hpp"

#include <memory>
#include <stdexcept>

#include "wallpush/sim2d/spring_plant.hpp"

namespace wallpush::app {

RunSummary run_on_plant(const Scenario& s, SampleSink* sink, Controller* controller) {
  if (s.plant == "rigid") return run_rigid(s, sink, controller);
  if (s.plant == "spring2d") return sim2d::run_spring2d(s, sink, controller);
  throw InputError(s.file, 0, "plant", "plant '" + s.plant + "' is not available in this build");
}

std::size_t plant_extra_columns(const Scenario& s) {
  return s.plant == "spring2d" ? sim2d::SpringPlant::kExtraColumns.size() : RigidPlant::kExtraColumns.size();
}

std::vector<PlotSpec> plant_plots(const Scenario& s) {
  if (s.plant != "spring2d") return {};
  std::vector<PlotSpec> p;
  PlotSpec pos{"ee_position.png", s.name + ": end-effector along the wall (shaded: slipping)", "position (m)",
               {{"ee_y", "end-effector y (along the wall)"}, {"ee_x", "end-effector x (wall normal)"}}};
  pos.shade_column = "stick";
  pos.shade_title = "slipping";
  p.push_back(pos);
  PlotSpec ratio{"force_ratio.png", s.name + ": friction use |lateral/normal| against mu_s and mu_k (shaded: slipping)",
                 "ratio (-)",
                 {{"force_ratio", "|F_{lateral} / F_{normal}| (Box2D contact)"},
                  {"mu_static", "{/Symbol m}_s"},
                  {"mu_kinetic", "{/Symbol m}_k"}}};
  ratio.shade_column = "stick";
  ratio.shade_title = "slipping";
  p.push_back(ratio);
  return p;
}

}  // namespace wallpush::app
