// Streamlines of a steady 2D velocity field, for the flow maps of Figs. 2 and 6
// (doc/DESIGN.md Sec. 8). A streamline solves dr/ds = v(r)/|v(r)| (arc length s), so its
// points are evenly spaced whatever the local speed; it is integrated by classical
// fourth-order Runge-Kutta and stops at the domain edge, where v is not finite, where
// |v| falls below a threshold, when it closes on itself, or after a maximum length.
// Gridded fields are bilinearly interpolated between the grid nodes (box centres).
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace plot {

using Point2 = std::array<double, 2>;
using Polyline = std::vector<Point2>;

// v(r), or nothing where the field is undefined (outside, NaN).
using VelocitySampler = std::function<std::optional<Point2>(const Point2&)>;

// Nodes x_i = x_first + i dx (i < nx), y_j = y_first + j dy (j < ny). With periodic_x
// the field repeats with period nx dx and the cell between the last and the first
// node column is interpolated across the wrap.
struct RegularGrid2D {
  double x_first = 0.0, dx = 1.0;
  std::size_t nx = 0;
  double y_first = 0.0, dy = 1.0;
  std::size_t ny = 0;
  bool periodic_x = false;
};

// Velocity components on the grid nodes, row-major [ny, nx] (x fastest).
struct GriddedVelocity {
  RegularGrid2D grid;
  std::vector<double> v_x, v_y;
};

// Bilinear interpolation; throws std::invalid_argument if the sizes disagree.
std::optional<Point2> interpolateVelocity(const GriddedVelocity& field, const Point2& r);
VelocitySampler samplerOf(const GriddedVelocity& field);

// The axis-aligned region a streamline may visit; a periodic x wraps instead of stopping.
struct TraceDomain {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  bool periodic_x = false;
};
TraceDomain domainOf(const RegularGrid2D& grid);  // the node hull (one period wide in x)

struct StreamlineSettings {
  double step = 0.1;          // arc-length step ds
  double max_length = 100.0;  // stop after this arc length (each direction)
  double min_speed = 0.0;     // stop where |v| < min_speed
  bool both_directions = true;
};

enum class StopReason { kEdge, kUndefined, kSlow, kClosed, kMaxLength };

// A streamline as pieces: a new piece starts where x wraps, so no segment crosses
// the domain. Tracing backwards and forwards, the backward part is reversed and
// joined to the forward part, so each piece runs along the flow.
struct Streamline {
  std::vector<Polyline> pieces;
  StopReason forward_stop = StopReason::kMaxLength;
  StopReason backward_stop = StopReason::kMaxLength;
};

Streamline traceStreamline(const VelocitySampler& velocity, const TraceDomain& domain,
                           const Point2& seed, const StreamlineSettings& settings);

std::vector<Streamline> traceStreamlines(const VelocitySampler& velocity, const TraceDomain& domain,
                                         const std::vector<Point2>& seeds,
                                         const StreamlineSettings& settings);

// count seeds evenly on the segment from a to b, ends included (count >= 2), or its midpoint.
std::vector<Point2> seedsOnLine(const Point2& a, const Point2& b, std::size_t count);
// An nx x ny lattice of seeds at the centres of equal cells of the domain.
std::vector<Point2> seedsEvenly(const TraceDomain& domain, std::size_t nx, std::size_t ny);

// gnuplot text: "x y" lines, one block per piece, blocks separated by a blank line.
std::string formatStreamlines(const std::vector<Streamline>& lines);

}  // namespace plot
