// Radius distributions: uniform by number, and a cumulative curve by volume or by number.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "distribution.h"
#include "helpers.h"

using namespace dem_specimen;

TEST(Distribution, Uniform) {
  const auto d = RadiusDistribution::uniform(1, 2);
  Rng rng(1);
  double s = 0, lo = 9, hi = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double r = d.sample(rng);
    s += r, lo = std::min(lo, r), hi = std::max(hi, r);
  }
  EXPECT_GE(lo, 1);
  EXPECT_LE(hi, 2);
  EXPECT_NEAR(s / n, 1.5, 0.005);
  EXPECT_NEAR(d.mean_r3(), (16 - 1) / 4.0, 1e-12);
  EXPECT_NEAR(d.polydispersity(), 1 / std::sqrt(12.0) / 1.5, 1e-12);
}

TEST(Distribution, CurveByVolumeReproducesPassingFractions) {
  const std::string f = spec_test::temp_name("grading.psd");
  {
    std::ofstream o(f);
    o << "# radius passing\n0.002 0\n0.004 0.3\n0.008 1.0\n";
  }
  const auto d = RadiusDistribution::curve_file(f, PsdBasis::Volume);
  EXPECT_DOUBLE_EQ(d.rmin(), 0.002);
  EXPECT_DOUBLE_EQ(d.rmax(), 0.008);
  Rng rng(2);
  double v_below = 0, v_mid = 0, v = 0;
  for (int i = 0; i < 400000; ++i) {
    const double r = d.sample(rng), w = r * r * r;
    v += w;
    if (r < 0.004) v_below += w;
    if (r < 0.006) v_mid += w;
  }
  EXPECT_NEAR(v_below / v, 0.3, 0.01);
  EXPECT_NEAR(v_mid / v, 0.65, 0.01);  // linear in between
  const auto dn = RadiusDistribution::curve_file(f, PsdBasis::Number);
  Rng rng2(3);
  int below = 0;
  for (int i = 0; i < 100000; ++i) below += dn.sample(rng2) < 0.004;
  EXPECT_NEAR(below / 1e5, 0.3, 0.01);
  std::remove(f.c_str());
}

TEST(Distribution, BadCurves) {
  EXPECT_THROW(RadiusDistribution::curve({{0.002, 0}}, PsdBasis::Volume), std::invalid_argument);
  EXPECT_THROW(RadiusDistribution::curve({{0.004, 0}, {0.002, 1}}, PsdBasis::Volume),
               std::invalid_argument);
  EXPECT_THROW(RadiusDistribution::curve({{0.002, 0.5}, {0.004, 0.2}}, PsdBasis::Volume),
               std::invalid_argument);
  EXPECT_THROW(RadiusDistribution::uniform(0, 1), std::invalid_argument);
}
