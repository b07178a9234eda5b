#include "io/fit_points.hpp"

#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace io {

std::vector<std::vector<double>> numericRows(const std::string& path, std::size_t columns) {
  std::istringstream in(readText(path));  // throws naming the path
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row(columns);
    for (double& x : row) fields >> x;
    if (!fields) throw std::runtime_error(path + ":" + std::to_string(number) + ": expected " + std::to_string(columns) + " numbers");
    rows.push_back(row);
  }
  return rows;
}

std::vector<FitPoint> readFitPoints(const std::string& path) {
  std::vector<FitPoint> points;
  for (const std::vector<double>& r : numericRows(path, 4)) points.push_back({r[0], r[1], r[2], r[3]});
  return points;
}

std::string fitInUse(const nlohmann::json& fits, const std::string& name) {
  if (!fits.contains(name)) return name;
  const nlohmann::json& by = fits.at(name).value("replaced_by", nlohmann::json(nullptr));
  if (!by.is_string()) return name;
  if (!fits.contains(by.get<std::string>()))
    throw std::runtime_error("fit " + name + " is replaced by " + by.get<std::string>() + ", which the file lacks");
  return by.get<std::string>();
}

}  // namespace io
