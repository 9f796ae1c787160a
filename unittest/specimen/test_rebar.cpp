// Rebar chains: mass per length rho_s pi phi^2 / 4, molecule = bar number, consecutive IDs,
// and no concrete DE overlapping a steel DE.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"

using namespace dem_specimen;

TEST(Rebar, LayoutAndMassPerLength) {
  const double o[3] = {0, 0, 0};
  const Container box = Container::make("box", {1, 1, 0.2}, o);
  RebarOptions ro;
  std::vector<Sphere> steel;
  const double phi = 0.012;
  auto bars = layout_bars({{{0.05, 0.5, 0.05}, {0.95, 0.5, 0.05}, phi}}, ro, box, steel);
  ASSERT_EQ(bars.size(), 1u);
  const Bar& b = bars[0];
  EXPECT_DOUBLE_EQ(b.radius, phi / 2);
  EXPECT_EQ(b.count, static_cast<long>(steel.size()));
  EXPECT_NEAR(b.spacing, 2 * b.radius, 0.05 * b.radius);
  EXPECT_NEAR(b.spacing * (b.count - 1), 0.9, 1e-12);
  // mass of one DE / spacing = steel density x bar section
  const double m = b.density * 4.0 / 3.0 * M_PI * std::pow(b.radius, 3);
  EXPECT_NEAR(m / b.spacing, 7850 * M_PI * phi * phi / 4, 1e-9 * m / b.spacing);
  EXPECT_DOUBLE_EQ(steel.front().x, 0.05);
  EXPECT_DOUBLE_EQ(steel.back().x, 0.95);

  // a DE sticking out of the container is an error naming the bar
  steel.clear();
  try {
    layout_bars({{{0.005, 0.5, 0.05}, {0.95, 0.5, 0.05}, phi}}, ro, box, steel);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--rebar #1"), std::string::npos);
  }
}

TEST(Rebar, ConcretePushedAwayAndChainsListed) {
  const Options o = spec_test::options(
      "--shape slab --size 0.3 0.2 0.1 --rmin 0.004 --rmax 0.008 --seed 2 --out unused.data"
      " --rebar 0.02 0.05 0.03 0.28 0.05 0.03 0.01 --rebar 0.02 0.15 0.03 0.28 0.15 0.07 0.016"
      " --rebar-spacing 0.012 --types concrete 3 steel 5");
  const Specimen s = generate(o);
  const SpecimenStats st = analyse(s, o);
  ASSERT_EQ(s.bars.size(), 2u);
  EXPECT_LE(st.overlap.max_cs, 1e-3 * st.radius.mean);
  EXPECT_LE(st.overlap.max_cc, 1e-3 * st.radius.mean);
  const auto atoms = atoms_of(s, st, o);
  ASSERT_EQ(atoms.size(), s.concrete.size() + s.steel.size());
  // concrete first (molecule 0), then each bar in order along it with its own molecule ID
  std::size_t k = s.concrete.size();
  for (std::size_t i = 0; i < k; ++i) ASSERT_EQ(atoms[i].molecule, 0);
  for (std::size_t bar = 0; bar < s.bars.size(); ++bar) {
    const Bar& b = s.bars[bar];
    const double phi = b.spec.diameter;
    for (long i = 0; i < b.count; ++i, ++k) {
      ASSERT_EQ(atoms[k].molecule, static_cast<long>(bar + 1));
      ASSERT_EQ(atoms[k].type, 5);
      const double m = atoms[k].density * 4.0 / 3.0 * M_PI * std::pow(atoms[k].radius, 3);
      ASSERT_NEAR(m / b.spacing, 7850 * M_PI * phi * phi / 4, 1e-9);
      if (i) {  // consecutive IDs are neighbours on the bar
        const double d = std::hypot(atoms[k].x - atoms[k - 1].x, atoms[k].y - atoms[k - 1].y,
                                    atoms[k].z - atoms[k - 1].z);
        ASSERT_NEAR(d, b.spacing, 1e-12);
      }
    }
  }
  EXPECT_EQ(atoms.front().type, 3);
}
