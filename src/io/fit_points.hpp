// The fit stage's points files ("x y se case", one row per point used, '#' comments),
// read back by the stages that use a fit's points: the rows as numbers, and as points;
// and which of a fits file's fits stands for a correlation.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace io {

// Every row of `columns` numbers; throws std::runtime_error "PATH:LINE: expected N numbers".
std::vector<std::vector<double>> numericRows(const std::string& path, std::size_t columns);

struct FitPoint {
  double x = 0.0, y = 0.0, se = 0.0, control = 0.0;  // control: the case (D_o or theta)
};
std::vector<FitPoint> readFitPoints(const std::string& path);

// The name of the fit a reader should use for `name` in a fits file's "fits" object: the
// fit recorded as replacing it ("replaced_by", a form the data do not determine), else
// itself. Throws std::runtime_error when the replacement is missing from the file.
std::string fitInUse(const nlohmann::json& fits, const std::string& name);

}  // namespace io
