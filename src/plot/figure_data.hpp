// gnuplot-ready text of the figures' data (doc/DESIGN.md Sec. 8): maps as 'x y value'
// blocks, a run's particles, the region-of-interest points of several cases, the
// density profile, and the velocity planes the streamlines are traced in.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "io/h5_file.hpp"
#include "plot/streamlines.hpp"

namespace plot {

struct Grid2 {
  std::vector<double> x, y;  // box centres
};
Grid2 readGrid(const io::H5Reader& in);
// The spacing of uniformly spaced centres; throws when there are fewer than 2.
double uniformSpacing(const std::vector<double>& centres, const std::string& what);

// "x y value" rows, blocks of constant y separated by blank lines (gnuplot image/pm3d).
std::string formatMap(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& values,
                      const std::string& header);

// 'x y z speed reinserted fixed' of every active or fixed particle of a run's final/.
std::string snapshotText(const std::string& run_h5);

// mean/<quantity> of a rheology file as a map (NaN outside the ROI when roi_only).
std::string quantityMapText(const std::string& rheology_h5, const std::string& quantity, bool roi_only);
// The ROI's extent as gnuplot variables roi_x_min ... roi_y_max (box centres +- half a
// spacing) and free_surface.
std::string roiExtentText(const std::string& rheology_h5);

// The velocity at the grid column nearest x = 0 of fields3d/velocity, [ny, nz].
struct YzVelocity {
  std::vector<double> z, y, v_x, v_y, v_z;
  double x = 0.0;
};
YzVelocity readYzVelocity(const std::string& fields_h5);
std::string yzSpeedMapText(const std::string& fields_h5);

// The mean velocity of a fields file in one plane as a gridded field: "xy" (v_x, v_y
// of mean/velocity, periodic in x) or "yz" (v_z, v_y at x ~ 0, periodic in z).
GriddedVelocity planeVelocity(const std::string& fields_h5, const std::string& plane);
// Streamlines of `field` seeded at `seeds` points on y = seed_y, step `step` (<= 0:
// a tenth of a box), stopping below 1e-3 of the largest speed.
std::vector<Streamline> seededStreamlines(const GriddedVelocity& field, double seed_y, std::size_t seeds, double step);

// 'Q1 Q1_se Q2 Q2_se ... case' of every ROI point with finite values, one gnuplot
// index per case; a filter (Q, R) keeps points with se(Q)/|Q| < R.
std::string roiTableText(const std::vector<std::string>& rheology_h5, const std::vector<std::string>& quantities,
                         const std::vector<std::pair<std::string, double>>& filters);

// 'y-y_base n n_se' of a fields file's profile/.
std::string densityProfileText(const std::string& fields_h5);

}  // namespace plot
