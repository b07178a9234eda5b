#include "plot/streamlines.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace plot {
namespace {

std::optional<Point2> unitDirection(const VelocitySampler& velocity, const Point2& r, double min_speed,
                                    StopReason* why) {
  const std::optional<Point2> v = velocity(r);
  if (!v || !std::isfinite((*v)[0]) || !std::isfinite((*v)[1])) {
    *why = StopReason::kUndefined;
    return std::nullopt;
  }
  const double speed = std::hypot((*v)[0], (*v)[1]);
  if (speed <= 0.0 || speed < min_speed) {
    *why = StopReason::kSlow;
    return std::nullopt;
  }
  return Point2{(*v)[0] / speed, (*v)[1] / speed};
}

// x wrapped into [x_min, x_max) for a periodic domain; unchanged otherwise.
Point2 wrapped(const TraceDomain& d, Point2 r) {
  if (d.periodic_x) {
    const double period = d.x_max - d.x_min;
    r[0] = d.x_min + std::fmod(std::fmod(r[0] - d.x_min, period) + period, period);
  }
  return r;
}

bool inside(const TraceDomain& d, const Point2& r) {
  const bool in_x = d.periodic_x || (r[0] >= d.x_min && r[0] <= d.x_max);
  return in_x && r[1] >= d.y_min && r[1] <= d.y_max;
}

// One RK4 step of dr/ds = sign v/|v|, evaluated on the unwrapped position.
std::optional<Point2> rk4Step(const VelocitySampler& velocity, const TraceDomain& d, const Point2& r,
                              double ds, double min_speed, StopReason* why) {
  auto dir = [&](const Point2& p) -> std::optional<Point2> {
    if (!inside(d, p)) {  // a stage of the step leaves the domain: the edge, not missing data
      *why = StopReason::kEdge;
      return std::nullopt;
    }
    return unitDirection(velocity, wrapped(d, p), min_speed, why);
  };
  const auto k1 = dir(r);
  if (!k1) return std::nullopt;
  const auto k2 = dir({r[0] + 0.5 * ds * (*k1)[0], r[1] + 0.5 * ds * (*k1)[1]});
  if (!k2) return std::nullopt;
  const auto k3 = dir({r[0] + 0.5 * ds * (*k2)[0], r[1] + 0.5 * ds * (*k2)[1]});
  if (!k3) return std::nullopt;
  const auto k4 = dir({r[0] + ds * (*k3)[0], r[1] + ds * (*k3)[1]});
  if (!k4) return std::nullopt;
  Point2 next;
  for (int c = 0; c < 2; ++c)
    next[c] = r[c] + ds / 6.0 * ((*k1)[c] + 2.0 * (*k2)[c] + 2.0 * (*k3)[c] + (*k4)[c]);
  return next;
}

// The unwrapped path from the seed in one direction (sign = +1 along the flow).
Polyline traceOneWay(const VelocitySampler& velocity, const TraceDomain& d, const Point2& seed,
                     const StreamlineSettings& s, double sign, StopReason* why) {
  Polyline path{seed};
  const double ds = sign * s.step;
  const std::size_t max_steps = static_cast<std::size_t>(std::ceil(s.max_length / s.step));
  for (std::size_t k = 0; k < max_steps; ++k) {
    const std::optional<Point2> next = rk4Step(velocity, d, path.back(), ds, s.min_speed, why);
    if (!next) return path;
    if (!inside(d, *next)) {
      *why = StopReason::kEdge;
      return path;
    }
    path.push_back(*next);
    // Closed: back within 3/4 of a step of the seed after going round (more than 3 steps away).
    if (path.size() > 4 && std::hypot((*next)[0] - seed[0], (*next)[1] - seed[1]) < 0.75 * s.step) {
      *why = StopReason::kClosed;
      return path;
    }
  }
  *why = StopReason::kMaxLength;
  return path;
}

// Splits an unwrapped path into wrapped pieces, a new one at each crossing of a period.
std::vector<Polyline> wrapIntoPieces(const TraceDomain& d, const Polyline& path) {
  std::vector<Polyline> pieces;
  if (path.empty()) return pieces;
  const double period = d.x_max - d.x_min;
  auto cell = [&](const Point2& r) { return d.periodic_x ? std::floor((r[0] - d.x_min) / period) : 0.0; };
  pieces.emplace_back();
  double current = cell(path.front());
  for (const Point2& r : path) {
    const double c = cell(r);
    if (c != current) {
      pieces.emplace_back();
      current = c;
    }
    pieces.back().push_back({r[0] - c * period, r[1]});
  }
  return pieces;
}

}  // namespace

std::optional<Point2> interpolateVelocity(const GriddedVelocity& f, const Point2& r) {
  const RegularGrid2D& g = f.grid;
  if (f.v_x.size() != g.nx * g.ny || f.v_y.size() != g.nx * g.ny || g.nx < 2 || g.ny < 2)
    throw std::invalid_argument("interpolateVelocity: v_x, v_y must hold nx*ny values with nx, ny >= 2 (nx = " +
                                std::to_string(g.nx) + ", ny = " + std::to_string(g.ny) + ")");
  double fx = (r[0] - g.x_first) / g.dx;
  const double fy = (r[1] - g.y_first) / g.dy;
  const double nx = static_cast<double>(g.nx);
  if (g.periodic_x) {
    fx = std::fmod(std::fmod(fx, nx) + nx, nx);
  } else if (fx < 0.0 || fx > nx - 1.0) {
    return std::nullopt;
  }
  if (!(fy >= 0.0 && fy <= static_cast<double>(g.ny) - 1.0)) return std::nullopt;
  std::size_t i0 = static_cast<std::size_t>(std::floor(fx));
  std::size_t j0 = static_cast<std::size_t>(std::floor(fy));
  if (!g.periodic_x && i0 == g.nx - 1) --i0;  // the right edge belongs to the last cell
  if (j0 == g.ny - 1) --j0;
  const std::size_t i1 = (i0 + 1) % g.nx;
  const std::size_t j1 = j0 + 1;
  const double tx = fx - static_cast<double>(i0), ty = fy - static_cast<double>(j0);
  auto blend = [&](const std::vector<double>& q) {
    return (1 - tx) * (1 - ty) * q[j0 * g.nx + i0] + tx * (1 - ty) * q[j0 * g.nx + i1] +
           (1 - tx) * ty * q[j1 * g.nx + i0] + tx * ty * q[j1 * g.nx + i1];
  };
  const Point2 v{blend(f.v_x), blend(f.v_y)};
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return std::nullopt;
  return v;
}

VelocitySampler samplerOf(const GriddedVelocity& field) {
  return [field](const Point2& r) { return interpolateVelocity(field, r); };
}

TraceDomain domainOf(const RegularGrid2D& g) {
  TraceDomain d;
  d.x_min = g.x_first;
  d.x_max = g.x_first + static_cast<double>(g.periodic_x ? g.nx : g.nx - 1) * g.dx;
  d.y_min = g.y_first;
  d.y_max = g.y_first + static_cast<double>(g.ny - 1) * g.dy;
  d.periodic_x = g.periodic_x;
  return d;
}

Streamline traceStreamline(const VelocitySampler& velocity, const TraceDomain& domain, const Point2& seed,
                           const StreamlineSettings& s) {
  if (!(s.step > 0.0) || !(s.max_length > 0.0))
    throw std::invalid_argument("traceStreamline: step = " + std::to_string(s.step) + ", max_length = " +
                                std::to_string(s.max_length) + " must both be > 0");
  Streamline line;
  Polyline forward = traceOneWay(velocity, domain, seed, s, +1.0, &line.forward_stop);
  Polyline path;
  if (s.both_directions && line.forward_stop != StopReason::kClosed) {
    Polyline backward = traceOneWay(velocity, domain, seed, s, -1.0, &line.backward_stop);
    path.assign(backward.rbegin(), backward.rend());
    path.insert(path.end(), forward.begin() + 1, forward.end());
  } else {
    line.backward_stop = line.forward_stop;
    path = std::move(forward);
  }
  if (path.size() >= 2) line.pieces = wrapIntoPieces(domain, path);
  return line;
}

std::vector<Streamline> traceStreamlines(const VelocitySampler& velocity, const TraceDomain& domain,
                                         const std::vector<Point2>& seeds, const StreamlineSettings& s) {
  std::vector<Streamline> lines;
  for (const Point2& seed : seeds) lines.push_back(traceStreamline(velocity, domain, seed, s));
  return lines;
}

std::vector<Point2> seedsOnLine(const Point2& a, const Point2& b, std::size_t count) {
  if (count == 0) return {};
  if (count == 1) return {Point2{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}};
  std::vector<Point2> seeds;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(count - 1);
    seeds.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
  }
  return seeds;
}

std::vector<Point2> seedsEvenly(const TraceDomain& d, std::size_t nx, std::size_t ny) {
  std::vector<Point2> seeds;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      seeds.push_back({d.x_min + (static_cast<double>(i) + 0.5) * (d.x_max - d.x_min) / static_cast<double>(nx),
                       d.y_min + (static_cast<double>(j) + 0.5) * (d.y_max - d.y_min) / static_cast<double>(ny)});
  return seeds;
}

std::string formatStreamlines(const std::vector<Streamline>& lines) {
  std::ostringstream text;
  text.precision(8);
  text << "# x y  (one block per streamline piece)\n";
  for (const Streamline& line : lines) {
    for (const Polyline& piece : line.pieces) {
      if (piece.size() < 2) continue;
      for (const Point2& r : piece) text << r[0] << " " << r[1] << "\n";
      text << "\n";
    }
  }
  return text.str();
}

}  // namespace plot
