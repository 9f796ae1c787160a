// The cell grid visits every pair closer than the cell edge exactly once, with a < b in slot
// order, whatever the tiling.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "cellgrid.h"
#include "rng.h"

using namespace dem_specimen;

TEST(CellGrid, AllNearPairsOnceInSlotOrder) {
  Rng rng(9);
  std::vector<Sphere> s(3000);
  for (auto& p : s) p = {rng.uniform(0, 1), rng.uniform(-1, 1), rng.uniform(2, 2.5), 0};
  const double lo[3] = {0, -1, 2}, hi[3] = {1, 1, 2.5}, h = 0.08;
  for (long tile : {1L, 200L, 100000L}) {  // tiles of 3 cells, 2 tiles, a single tile
    CellGrid g;
    g.build(s.data(), s.size(), lo, hi, h, tile);
    const auto& ord = g.order();
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    long visits = 0, last_begin = -1;
    bool ordered = true;
    g.for_each_pair(
        [&](std::uint32_t a) {
          ordered &= static_cast<long>(a) > last_begin;
          last_begin = a;
        },
        [&](std::uint32_t a, std::uint32_t b) {
          ordered &= a < b;
          ++visits;
          const std::uint32_t i = ord[a], j = ord[b];
          seen.insert({std::min(i, j), std::max(i, j)});
        });
    EXPECT_TRUE(ordered) << tile;
    EXPECT_EQ(visits, static_cast<long>(seen.size())) << "a pair visited twice, tile " << tile;
    EXPECT_EQ(last_begin, static_cast<long>(s.size()) - 1);
    for (std::uint32_t i = 0; i < s.size(); ++i)
      for (std::uint32_t j = i + 1; j < s.size(); ++j) {
        const double dx = s[i].x - s[j].x, dy = s[i].y - s[j].y, dz = s[i].z - s[j].z;
        if (dx * dx + dy * dy + dz * dz < h * h) {
          ASSERT_TRUE(seen.count({i, j})) << "missed pair " << i << " " << j << ", tile " << tile;
        }
      }
  }
}
