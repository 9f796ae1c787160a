// The contact search of the device contact detection (demc/contact_grid.h, the functions the
// CUDA kernels call) run on the host: against an all-pairs search on random polydisperse DEs,
// with a hash table small enough that many cells collide, with DEs far outside the packing, and
// the overflow and non-finite-position guards.
#include "demc/contact_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

struct Scene {
  std::vector<double> x, r;
  int n() const { return (int) r.size(); }
};

Scene random_scene(int n, double box, unsigned seed)
{
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, box), ur(1.0, 2.0);
  Scene s;
  for (int i = 0; i < n; i++) {
    for (int d = 0; d < 3; d++) s.x.push_back(u(g));
    s.r.push_back(ur(g));
  }
  return s;
}

// the kernels' build on the host: hash, stable sort by bucket, bucket start table, search
std::vector<std::vector<int>> grid_lists(const Scene &s, double skin, unsigned table, bool *over_any)
{
  const double rmax = *std::max_element(s.r.begin(), s.r.end());
  demc::GridView g;
  g.inv = 1.0 / (2.0 * rmax + skin);
  g.skin = skin;
  g.mask = table - 1;
  std::vector<unsigned> h(s.n());
  for (int i = 0; i < s.n(); i++) {
    int c[3] = {0, 0, 0};
    demc::cell_of(s.x.data(), i, g.inv, c);
    h[i] = demc::cell_hash(c[0], c[1], c[2], g.mask);
  }
  std::vector<int> idx(s.n());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return h[a] < h[b]; });
  std::vector<int> start(table + 1, 0);
  for (int i = 0; i < s.n(); i++) start[h[i] + 1]++;
  for (unsigned k = 0; k < table; k++) start[k + 1] += start[k];
  g.cellstart = start.data();
  g.idx_s = idx.data();
  std::vector<std::vector<int>> out(s.n());
  *over_any = false;
  for (int i = 0; i < s.n(); i++) {
    int list[demc::GRID_MAXC];
    bool over = false;
    const int m = demc::grid_partners(i, g, s.x.data(), s.r.data(), list, over);
    out[i].assign(list, list + m);
    *over_any = *over_any || over;
  }
  return out;
}

std::set<std::pair<int, int>> all_pairs(const Scene &s, double skin)
{
  std::set<std::pair<int, int>> p;
  for (int i = 0; i < s.n(); i++)
    for (int j = i + 1; j < s.n(); j++) {
      double d2 = 0.0;
      for (int d = 0; d < 3; d++) d2 += (s.x[3 * j + d] - s.x[3 * i + d]) * (s.x[3 * j + d] - s.x[3 * i + d]);
      const double rc = s.r[i] + s.r[j] + skin;
      if (d2 < rc * rc) p.insert({i, j});
    }
  return p;
}

void expect_same(const Scene &s, double skin, unsigned table)
{
  bool over = false;
  const auto lists = grid_lists(s, skin, table, &over);
  EXPECT_FALSE(over);
  std::set<std::pair<int, int>> found;
  size_t total = 0;
  for (int i = 0; i < s.n(); i++) {
    for (size_t k = 0; k < lists[i].size(); k++) {
      EXPECT_GT(lists[i][k], i);
      if (k) EXPECT_LT(lists[i][k - 1], lists[i][k]) << "partners must ascend, once each";
      found.insert({i, lists[i][k]});
    }
    total += lists[i].size();
  }
  const auto ref = all_pairs(s, skin);
  EXPECT_EQ(total, ref.size()) << "each pair exactly once";
  EXPECT_TRUE(found == ref);
  EXPECT_GT(ref.size(), (size_t) s.n()) << "the scene must be dense enough to test something";
}

}    // namespace

TEST(ContactGrid, SameCandidatesAsAllPairs)
{
  // 3,000 DEs of radius 1-2 in a 30^3 box (about 15 % solid): the device's table size (2N)
  expect_same(random_scene(3000, 30.0, 1), 0.3, 8192);
}

TEST(ContactGrid, HashCollisionsChangeNothing)
{
  // 64 buckets for about 1,000 occupied cells: most of the 27 cells of a search share buckets
  expect_same(random_scene(3000, 30.0, 2), 0.3, 64);
  expect_same(random_scene(800, 15.0, 3), 0.0, 16);
}

TEST(ContactGrid, FarAwayAndNegativePositions)
{
  Scene s = random_scene(1500, 25.0, 4);
  for (int i = 0; i < 20; i++) {    // debris thrown far away (and to negative coordinates)
    s.x[3 * i] = -4.0e4 - 3.0 * i;
    s.x[3 * i + 1] = 1.0e5;
    s.x[3 * i + 2] = -7.0;
  }
  expect_same(s, 0.5, 4096);
}

TEST(ContactGrid, OverflowAndNonFinitePositionsAreFlagged)
{
  // 80 DEs within one cut-off of DE 0: more than GRID_MAXC partners
  Scene s = random_scene(80, 1.0, 5);
  bool over = false;
  grid_lists(s, 0.1, 256, &over);
  EXPECT_TRUE(over);
  // a NaN position: no cell, no partners (the kernel reports the DE instead)
  Scene t = random_scene(50, 10.0, 6);
  t.x[0] = std::nan("");
  int c[3];
  EXPECT_FALSE(demc::cell_of(t.x.data(), 0, 0.2, c));
  const auto lists = grid_lists(t, 0.2, 128, &over);
  EXPECT_TRUE(lists[0].empty());
}

TEST(ContactGrid, StartTableOfSortedKeys)
{
  // keys with gaps, repeats, a first key above 0 and a last key below nkeys - 1
  std::mt19937_64 g(9);
  for (int trial = 0; trial < 50; trial++) {
    const int nkeys = 1 + (int) (g() % 300), m = 1 + (int) (g() % 500);
    std::vector<unsigned> keys(m);
    for (auto &k : keys) k = (unsigned) (g() % nkeys);
    std::sort(keys.begin(), keys.end());
    std::vector<int> start(nkeys + 1, -7);
    for (int p = m - 1; p >= 0; p--) demc::key_starts_at(p, keys.data(), m, nkeys, start.data());
    for (int k = 0; k <= nkeys; k++) {
      const int ref = (int) (std::lower_bound(keys.begin(), keys.end(), (unsigned) k) - keys.begin());
      ASSERT_EQ(start[k], ref) << "key " << k << " of " << nkeys << ", " << m << " keys";
    }
  }
}
