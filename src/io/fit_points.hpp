// The fit stage's points files ("x y se case", one row per point used, '#' comments),
// read back by the stages that use a fit's points: the rows as numbers, and as points.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace io {

// Every row of `columns` numbers; throws std::runtime_error "PATH:LINE: expected N numbers".
std::vector<std::vector<double>> numericRows(const std::string& path, std::size_t columns);

struct FitPoint {
  double x = 0.0, y = 0.0, se = 0.0, control = 0.0;  // control: the case (D_o or theta)
};
std::vector<FitPoint> readFitPoints(const std::string& path);

}  // namespace io
