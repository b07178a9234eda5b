// Constant lists written straight from the source, as the stages write their small
// arrays (a region-of-interest mask {1, 1, 1, 0}): GCC 12.2 with AVX-512 built such a
// list by broadcasting its first element (cmake/CompilerChecks.cmake). Each list here is
// n - 1 copies of a then one b, for n = 1 to 9 and three element types; what is read
// back is held against a loop that builds the same list element by element, so a
// miscompiled constant fails by its length and type.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/h5_file.hpp"
#include "scratch_dir.hpp"

namespace {

// n - 1 copies of a, then b, built one element at a time
template <typename T>
std::vector<T> expectedList(std::size_t n, T a, T b) {
  std::vector<T> v;
  for (std::size_t k = 0; k + 1 < n; ++k) v.push_back(a);
  v.push_back(b);
  return v;
}

std::vector<std::int64_t> widened(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

TEST(H5ConstantLists, Int64Uint8AndDoubleListsOfOneToNineRoundTrip) {
  const std::string path = scratch() + "/lists.h5";
  {
    io::H5Writer w(path);
    w.writeInts("int64/1", {-3}, {1});
    w.writeInts("int64/2", {1, 0}, {2});
    w.writeInts("int64/3", {1, 1, 0}, {3});
    w.writeInts("int64/4", {1, 1, 1, 0}, {2, 2});
    w.writeInts("int64/5", {1, 1, 1, 1, 0}, {5});
    w.writeInts("int64/6", {1, 1, 1, 1, 1, 0}, {2, 3});
    w.writeInts("int64/7", {1, 1, 1, 1, 1, 1, 0}, {7});
    w.writeInts("int64/8", {1, 1, 1, 1, 1, 1, 1, 0}, {2, 4});
    w.writeInts("int64/9", {1, 1, 1, 1, 1, 1, 1, 1, 0}, {3, 3});
    w.writeInts("uint8/1", widened({9}), {1});
    w.writeInts("uint8/2", widened({1, 0}), {2});
    w.writeInts("uint8/3", widened({1, 1, 0}), {3});
    w.writeInts("uint8/4", widened({1, 1, 1, 0}), {2, 2});
    w.writeInts("uint8/5", widened({1, 1, 1, 1, 0}), {5});
    w.writeInts("uint8/6", widened({1, 1, 1, 1, 1, 0}), {6});
    w.writeInts("uint8/7", widened({1, 1, 1, 1, 1, 1, 0}), {7});
    w.writeInts("uint8/8", widened({1, 1, 1, 1, 1, 1, 1, 0}), {8});
    w.writeInts("uint8/9", widened({1, 1, 1, 1, 1, 1, 1, 1, 0}), {9});
    w.writeDoubles("double/1", {0.25}, {1});
    w.writeDoubles("double/2", {0.6, -1.5}, {2});
    w.writeDoubles("double/3", {0.6, 0.6, -1.5}, {3});
    w.writeDoubles("double/4", {0.6, 0.6, 0.6, -1.5}, {2, 2});
    w.writeDoubles("double/5", {0.6, 0.6, 0.6, 0.6, -1.5}, {5});
    w.writeDoubles("double/6", {0.6, 0.6, 0.6, 0.6, 0.6, -1.5}, {3, 2});
    w.writeDoubles("double/7", {0.6, 0.6, 0.6, 0.6, 0.6, 0.6, -1.5}, {7});
    w.writeDoubles("double/8", {0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, -1.5}, {4, 2});
    w.writeDoubles("double/9", {0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, -1.5}, {9});
  }
  const io::H5Reader r(path);
  for (std::size_t n = 1; n <= 9; ++n) {
    const std::string k = std::to_string(n);
    const std::int64_t last = n == 1 ? -3 : 0;
    EXPECT_EQ(r.readInts("int64/" + k), expectedList<std::int64_t>(n, 1, last)) << "int64 list of " << n;
    EXPECT_EQ(r.readInts("uint8/" + k), expectedList<std::int64_t>(n, 1, n == 1 ? 9 : 0)) << "uint8 list of " << n;
    EXPECT_EQ(r.readDoubles("double/" + k), expectedList<double>(n, 0.6, n == 1 ? 0.25 : -1.5))
        << "double list of " << n;
  }
}
