// The planar linear flows of a given flow type psi (paper Sec. II, Fig. 6): in the
// local frame v_x' = gdot y', v_y' = psi gdot x' (doc/DESIGN.md Sec. 5), so psi = -1 is a
// rotation, 0 simple shear and 1 pure extension. Streamlines are the level sets of
// y^2 - psi x^2, seeded here on both axes of the square [-half_width, half_width]^2.
#pragma once
#include <string>
#include <vector>

#include "plot/streamlines.hpp"

namespace plot {

struct FlowTypeView {
  double half_width = 1.0;    // the square shown
  std::size_t seeds_per_axis = 9;  // on x = 0 and on y = 0 each
  double step = 0.01;          // arc-length step
};

Point2 flowTypeVelocity(double psi, const Point2& r, double shear_rate = 1.0);

// Throws std::invalid_argument if psi is outside [-1, 1] (the range of flow types).
std::vector<Streamline> flowTypeStreamlines(double psi, const FlowTypeView& view);

}  // namespace plot
