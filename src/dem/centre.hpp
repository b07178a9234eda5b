// A sphere's centre and radius as one 32-byte line, a copy of the particles' arrays
// that the drift keeps current: the AVX-512 distance test reads a pair's two spheres as
// two loads and turns eight pairs' lines into vectors by transposes in registers,
// where gathering the four values one lane at a time cost it most of its time.
#pragma once

namespace dem {

struct alignas(32) Centre {
  double x = 0.0, y = 0.0, z = 0.0, radius = 0.0;
};

}  // namespace dem
