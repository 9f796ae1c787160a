// Containers: geometry, and every sphere inside (centre at least R from each wall).
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"
#include "stats.h"

using namespace dem_specimen;

TEST(Containers, Geometry) {
  const double o[3] = {1, 2, 3};
  const Container box = Container::make("box", {1, 2, 3}, o);
  EXPECT_DOUBLE_EQ(box.volume(), 6);
  EXPECT_DOUBLE_EQ(box.area(), 22);
  EXPECT_DOUBLE_EQ(box.depth(1.5, 3, 4.5), 0.5);
  const Container cyl = Container::make("cylinder", {2, 4}, nullptr);
  EXPECT_NEAR(cyl.volume(), M_PI * 4, 1e-12);
  EXPECT_DOUBLE_EQ(cyl.depth(0, 0, 2), 1);
  EXPECT_DOUBLE_EQ(cyl.depth(0.5, 0, 0.2), 0.2);
  const Container sph = Container::make("sphere", {2}, nullptr);
  EXPECT_NEAR(sph.volume(), 4.0 / 3.0 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(sph.depth(0, 0.25, 0), 0.75);
  EXPECT_THROW(Container::make("cone", {1}, nullptr), std::invalid_argument);
  EXPECT_THROW(Container::make("cylinder", {1, 2, 3}, nullptr), std::invalid_argument);
}

static void expect_inside(const std::string& args, double min_phi) {
  const Options o = spec_test::options(args);
  const Specimen s = generate(o);
  const SpecimenStats st = analyse(s, o);
  ASSERT_GT(s.concrete.size(), 500u);
  for (const Sphere& p : s.concrete)
    ASSERT_GE(s.container.depth(p.x, p.y, p.z), p.r * (1 - 1e-12))
        << p.x << " " << p.y << " " << p.z;
  EXPECT_LE(st.overlap.max_cc, 1e-3 * st.radius.mean);
  EXPECT_LE(st.overlap.max_wall, 0);
  EXPECT_GE(st.phi, min_phi);
  // no sphere strays outside the bounding box either
  double lo[3], hi[3];
  s.container.bounds(lo, hi);
  for (const Sphere& p : s.concrete) {
    ASSERT_GE(p.x - p.r, lo[0] - 1e-12);
    ASSERT_LE(p.z + p.r, hi[2] + 1e-12);
  }
}

TEST(Containers, CylinderContainment) {
  expect_inside(
      "--shape cylinder --size 0.16 0.32 --rmin 0.005 --rmax 0.01 --seed 3 --out unused.data"
      " --origin 0.5 -0.5 1",
      0.55);
}

TEST(Containers, SphereContainment) {
  expect_inside("--shape sphere --size 0.2 --rmin 0.005 --rmax 0.01 --seed 4 --out unused.data",
                0.52);
}

TEST(Containers, SlabIsABox) {
  const Options o = spec_test::options(
      "--shape slab --size 0.2 0.2 0.06 --rmin 0.004 --rmax 0.008 --out unused.data");
  const Specimen s = generate(o);
  EXPECT_EQ(std::string(s.container.name()), "slab");
  EXPECT_DOUBLE_EQ(s.container.volume(), 0.2 * 0.2 * 0.06);
  for (const Sphere& p : s.concrete) ASSERT_GE(s.container.depth(p.x, p.y, p.z), p.r * (1 - 1e-12));
}
