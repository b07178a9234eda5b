// The grid of Heaviside coarse-graining boxes (paper Sec. II; doc/DESIGN.md Sec. 4).
//
// Box b of an axis has centre x_b = lo + (b + 0.5) h (spacing h) and contains the
// points with |x - x_b| <= w/2 (width w, default w = h = d). A periodic axis of
// period n h wraps: the distance is the minimum image. When h == w every point
// lies in exactly one box of that axis (the fast path); a point on a face between
// two boxes then goes to the upper box (floor), so it is counted once.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace cg {

struct GridAxis {
  double lo = 0.0;         // lower edge: first centre is lo + h/2
  std::size_t count = 1;   // number of boxes n
  double spacing = 1.0;    // distance between centres h
  double width = 1.0;      // box width w along this axis
  bool periodic = false;   // wraps with period n h

  double centre(std::size_t b) const { return lo + (static_cast<double>(b) + 0.5) * spacing; }
  double period() const { return static_cast<double>(count) * spacing; }
  bool exactTiling() const { return spacing == width; }
};

// One membership of a point: the box index along an axis and the offset
// x - x_b (minimum image on a periodic axis).
struct AxisHit {
  std::size_t box;
  double offset;
};

class BoxGrid {
 public:
  // Throws std::invalid_argument naming the axis and value when a count is 0, a
  // spacing or width is not positive and finite, or a periodic width is not
  // smaller than its period (a box would then meet itself).
  BoxGrid(GridAxis x, GridAxis y, GridAxis z);

  const GridAxis& axis(int a) const { return axes_[a]; }
  const GridAxis& x() const { return axes_[0]; }
  const GridAxis& y() const { return axes_[1]; }
  const GridAxis& z() const { return axes_[2]; }
  std::size_t boxCount() const { return axes_[0].count * axes_[1].count * axes_[2].count; }
  // Row-major [z][y][x] index (x fastest), as the files store it.
  std::size_t index(std::size_t ix, std::size_t iy, std::size_t iz) const {
    return (iz * axes_[1].count + iy) * axes_[0].count + ix;
  }
  double boxVolume() const { return axes_[0].width * axes_[1].width * axes_[2].width; }

  // Appends to `hits` (cleared first) every box of axis `a` containing coordinate
  // `coord`, with the offset coord - x_b. At most ceil(w/h) + 1 hits.
  void axisHits(int a, double coord, std::vector<AxisHit>& hits) const;
  // Fast-path lookup for an exactly tiled axis (h == w): the one box, or false
  // when the coordinate is outside a non-periodic axis. Inline: a sample calls it
  // three times for every particle and contact.
  bool tiledHit(int a, double coord, AxisHit& hit) const {
    const GridAxis& g = axes_[a];
    const double u = relative(g, coord);
    if (!(u >= 0.0)) return false;  // below lo (or NaN)
    const double cell = std::floor(u / g.spacing);
    if (cell >= static_cast<double>(g.count) && !g.periodic) return false;  // above a bounded axis
    std::size_t b = static_cast<std::size_t>(cell);
    if (b >= g.count) b = g.count - 1;  // periodic round-off at u just below the period
    hit.box = b;
    hit.offset = u - (static_cast<double>(b) + 0.5) * g.spacing;
    return true;
  }
  // Coordinate relative to lo, wrapped into [0, period) on a periodic axis.
  static double relative(const GridAxis& g, double coord) {
    double u = coord - g.lo;
    if (g.periodic) {
      const double period = g.period();
      if (u >= 0.0 && u < period) return u;  // inside already (most points): floor(u / period) = 0
      u -= period * std::floor(u / period);
      if (u >= period) u = 0.0;  // round-off of the wrap
    }
    return u;
  }

  // The grid averaged over the periodic z: one z box covering all of them, with
  // width n_z w so the box volume is the summed volume of the z boxes.
  BoxGrid zAveraged() const;

 private:
  std::array<GridAxis, 3> axes_;
};

// Every box containing point p: its flat index and the offset r - r_b
// (minimum image on periodic axes). Written to `hits` (cleared first).
struct BoxHit {
  std::size_t box;
  std::array<double, 3> offset;
};
void boxesContaining(const BoxGrid& grid, const std::array<double, 3>& p,
                     std::vector<BoxHit>& hits);

}  // namespace cg
