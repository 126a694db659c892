// wallpush/sliding/slip_plant.cpp: the slipping plants' two plots (slip_plant.hpp).
#include "wallpush/sliding/slip_plant.hpp"

namespace wallpush::sliding {

std::vector<PlotSpec> slip_plots(const Scenario& s, const SlipPlotText& text) {
  PlotSpec pos{"ee_position.png", s.name + ": " + text.position_title, "position (m)", text.positions};
  PlotSpec ratio{"force_ratio.png", s.name + ": " + text.ratio_title, "ratio (-)",
                 {{"force_ratio", text.ratio_legend}, {"mu_static", "{/Symbol m}_s"}, {"mu_kinetic", "{/Symbol m}_k"}}};
  for (PlotSpec* p : {&pos, &ratio}) {
    p->shade_column = "stick";
    p->shade_title = text.shade_title;
  }
  return {pos, ratio};
}

}  // namespace wallpush::sliding
