// Links per DE for a gamma, and the choice of gamma for a target mean (bulk and overall).
#include <gtest/gtest.h>

#include "helpers.h"

using namespace dem_specimen;

TEST(Links, GammaHitsTargetWithin2Percent) {
  const Options o = spec_test::options(
      "--shape box --size 0.2 0.2 0.2 --rmin 0.004 --rmax 0.008 --seed 5 --out unused.data"
      " --target-links 12 --gamma 1.2");
  const Specimen s = generate(o);
  const SpecimenStats st = analyse(s, o);
  ASSERT_TRUE(st.has_target);
  EXPECT_TRUE(st.target_bulk);
  EXPECT_NEAR(st.at_chosen.bulk, 12, 0.02 * 12);
  EXPECT_GT(st.chosen_gamma, 1.0);
  EXPECT_LT(st.chosen_gamma, 1.8);
  // recount independently: pairs with D <= gamma (Ri + Rj), bulk = links of interior DEs
  const auto& c = s.concrete;
  long links_interior = 0, n_interior = 0, pairs = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool in = s.container.depth(c[i].x, c[i].y, c[i].z) >= st.interior_depth;
    n_interior += in;
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (i == j) continue;
      const double dx = c[i].x - c[j].x, dy = c[i].y - c[j].y, dz = c[i].z - c[j].z;
      const double g = st.chosen_gamma * (c[i].r + c[j].r);
      if (dx * dx + dy * dy + dz * dz <= g * g) {
        links_interior += in;
        pairs += j > i;
      }
    }
  }
  EXPECT_EQ(n_interior, st.at_chosen.n_interior);
  EXPECT_NEAR(static_cast<double>(links_interior) / n_interior, st.at_chosen.bulk, 1e-12);
  EXPECT_NEAR(2.0 * pairs / c.size(), st.at_chosen.overall, 1e-12);
  // more links with a larger gamma; the surface DEs have fewer
  ASSERT_TRUE(st.has_gamma);
  EXPECT_LT(st.at_gamma.bulk, st.at_chosen.bulk);
  EXPECT_LT(st.at_chosen.overall, st.at_chosen.bulk);
}

TEST(Links, OverallBasis) {
  const Options o = spec_test::options(
      "--shape box --size 0.12 0.12 0.12 --rmin 0.004 --rmax 0.008 --out unused.data"
      " --target-links 10 --links-basis overall");
  const Specimen s = generate(o);
  const SpecimenStats st = analyse(s, o);
  ASSERT_TRUE(st.has_target);
  EXPECT_FALSE(st.target_bulk);
  EXPECT_NEAR(st.at_chosen.overall, 10, 0.02 * 10);
}

TEST(Links, TableSteps) {
  // three spheres on a line, touching: 2 pairs at ratio 1, 1 pair at ratio 2
  std::vector<Sphere> s = {{0, 0, 0, 0.5}, {1, 0, 0, 0.5}, {2, 0, 0, 0.5}};
  const Container box = Container::make("box", {10, 10, 10}, nullptr);
  for (auto& p : s) p.x += 4, p.y += 5, p.z += 5;
  LinkTable t(s, box, 0, 2.5);
  EXPECT_NEAR(t.at(1.0).overall, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(t.at(2.0).overall, 2.0, 1e-12);
  const double g = t.choose(4.0 / 3.0, false);
  EXPECT_GT(g, 1.0);
  EXPECT_LT(g, 2.0);
}
