#include "cg/box_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cg {

namespace {

const char* axisName(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

void validateAxis(int a, const GridAxis& g) {
  const std::string name = std::string("grid axis ") + axisName(a);
  if (g.count == 0) throw std::invalid_argument(name + ": count is 0, must be >= 1");
  if (!(std::isfinite(g.lo)))
    throw std::invalid_argument(name + ": lo = " + std::to_string(g.lo) + ", must be finite");
  if (!(g.spacing > 0.0) || !std::isfinite(g.spacing))
    throw std::invalid_argument(name + ": spacing = " + std::to_string(g.spacing) +
                                ", must be positive and finite");
  if (!(g.width > 0.0) || !std::isfinite(g.width))
    throw std::invalid_argument(name + ": width = " + std::to_string(g.width) +
                                ", must be positive and finite");
  if (g.periodic && !(g.width < g.period()))
    throw std::invalid_argument(name + ": width = " + std::to_string(g.width) +
                                " on a periodic axis of period " + std::to_string(g.period()) +
                                ", must be smaller than the period");
}

}  // namespace

BoxGrid::BoxGrid(GridAxis x, GridAxis y, GridAxis z) : axes_{x, y, z} {
  for (int a = 0; a < 3; ++a) validateAxis(a, axes_[a]);
}

void BoxGrid::axisHits(int a, double coord, std::vector<AxisHit>& hits) const {
  hits.clear();
  const GridAxis& g = axes_[a];
  const double u = relative(g, coord);
  if (!std::isfinite(u)) return;
  const double half = 0.5 * g.width;
  // Candidates from the inequality |u - (b + 1/2) h| <= w/2, widened by one
  // on each side so round-off in floor/ceil never drops a box; the exact test
  // below decides.
  const long long first = static_cast<long long>(std::ceil((u - half) / g.spacing - 0.5)) - 1;
  const long long last = static_cast<long long>(std::floor((u + half) / g.spacing - 0.5)) + 1;
  const long long n = static_cast<long long>(g.count);
  for (long long b = first; b <= last; ++b) {
    const double offset = u - (static_cast<double>(b) + 0.5) * g.spacing;
    if (std::abs(offset) > half) continue;
    long long wrapped = b;
    if (g.periodic) {
      wrapped = ((b % n) + n) % n;
    } else if (b < 0 || b >= n) {
      continue;
    }
    hits.push_back({static_cast<std::size_t>(wrapped), offset});
  }
}

BoxGrid BoxGrid::zAveraged() const {
  GridAxis z = axes_[2];
  const double n = static_cast<double>(z.count);
  z.spacing *= n;
  z.width *= n;
  z.count = 1;
  z.periodic = false;  // one box: nothing to wrap into
  return BoxGrid(axes_[0], axes_[1], z);
}

void boxesContaining(const BoxGrid& grid, const std::array<double, 3>& p,
                     std::vector<BoxHit>& hits) {
  hits.clear();
  std::vector<AxisHit> hx, hy, hz;
  grid.axisHits(0, p[0], hx);
  grid.axisHits(1, p[1], hy);
  grid.axisHits(2, p[2], hz);
  for (const AxisHit& kz : hz)
    for (const AxisHit& ky : hy)
      for (const AxisHit& kx : hx)
        hits.push_back({grid.index(kx.box, ky.box, kz.box), {kx.offset, ky.offset, kz.offset}});
}

}  // namespace cg
