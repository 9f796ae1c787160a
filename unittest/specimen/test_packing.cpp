// Packing quality on a box of ~20k spheres with Rmax/Rmin = 2: solid fraction, overlaps,
// isotropy of the contact fabric, radius range. One packing, shared by the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "helpers.h"
#include "packing.h"
#include "stats.h"

using namespace dem_specimen;

namespace {

struct Box20k {
  Options opt;
  Specimen spec;
  SpecimenStats st;
};

const Box20k& box20k() {
  static std::unique_ptr<Box20k> b;
  if (!b) {
    b.reset(new Box20k);
    b->opt = spec_test::options(
        "--shape box --size 0.32 0.32 0.32 --rmin 0.004 --rmax 0.008 --seed 7 --out unused.data");
    b->spec = generate(b->opt);
    b->st = analyse(b->spec, b->opt);
  }
  return *b;
}

}  // namespace

TEST(Packing, About20kSpheres) {
  const auto& b = box20k();
  EXPECT_GT(b.spec.concrete.size(), 18000u);
  EXPECT_LT(b.spec.concrete.size(), 22000u);
  EXPECT_TRUE(b.spec.packing.converged);
}

TEST(Packing, SolidFractionAtLeast060) {
  const auto& b = box20k();
  // honest: sphere volume over the container volume, wall effect included
  const double phi = solid_fraction(b.spec.concrete, b.spec.container);
  EXPECT_GE(phi, 0.60);
  EXPECT_DOUBLE_EQ(phi, b.st.phi);
  EXPECT_GT(b.st.phi_interior, phi);  // the walls loosen the packing
}

TEST(Packing, NoOverlapAbove1e3MeanRadius) {
  const auto& b = box20k();
  const double rm = b.st.radius.mean;
  EXPECT_LE(b.st.overlap.max_cc, 1e-3 * rm);
  EXPECT_LE(b.st.overlap.max_wall, 1e-3 * rm);
  // brute force over a sub-block, independent of the cell grid
  const auto& s = b.spec.concrete;
  double worst = -1;
  for (std::size_t i = 0; i < s.size(); i += 7)
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (i == j) continue;
      const double dx = s[i].x - s[j].x, dy = s[i].y - s[j].y, dz = s[i].z - s[j].z;
      worst = std::max(worst, s[i].r + s[j].r - std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  EXPECT_LE(worst, 1e-3 * rm);
}

TEST(Packing, FabricIsotropicWithin5Percent) {
  const auto& b = box20k();
  const Fabric& f = b.st.fabric;
  EXPECT_GT(f.contacts, 5000);
  EXPECT_NEAR(f.eig[0] + f.eig[1] + f.eig[2], 1.0, 1e-12);
  EXPECT_GE(f.eig[0] / f.eig[2], 0.95) << f.eig[0] << " " << f.eig[1] << " " << f.eig[2];
  EXPECT_LE(f.anisotropy, 0.05);
}

TEST(Packing, RadiiInRangeAndUniform) {
  const auto& b = box20k();
  EXPECT_GE(b.st.radius.min, 0.004);
  EXPECT_LE(b.st.radius.max, 0.008);
  EXPECT_NEAR(b.st.radius.mean, 0.006, 0.0001);                      // uniform by number
  EXPECT_NEAR(b.st.radius.stddev, 0.004 / std::sqrt(12.0), 0.0001);  // (rmax - rmin) / sqrt 12
}

TEST(Packing, InsideTheBox) {
  const auto& b = box20k();
  for (const Sphere& p : b.spec.concrete)
    ASSERT_GE(b.spec.container.depth(p.x, p.y, p.z), p.r * (1 - 1e-12));
}

TEST(Packing, DensityFromSolidFraction) {
  const auto& b = box20k();
  EXPECT_NEAR(b.st.concrete_density * b.st.phi_concrete, 2400, 1e-9);
}

TEST(Packing, StrictCleanupWhenIterationsRunOut) {
  // far too few iterations: the strict phase must still leave no overlap
  auto o = spec_test::options(
      "--shape box --size 0.08 0.08 0.08 --rmin 0.004 --rmax 0.008 --out unused.data "
      "--max-iterations 50");
  const Specimen s = generate(o);
  EXPECT_FALSE(s.packing.converged);
  EXPECT_GT(s.packing.removed_strict, 0);
  const OverlapStats ov = overlaps(s.concrete, {}, s.container);
  EXPECT_LE(ov.max_cc, 0);
  EXPECT_LE(ov.max_wall, 0);
}
