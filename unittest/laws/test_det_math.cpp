// The deterministic transcendental functions of demc/hd.h (same bits on host and device): their
// accuracy against the C library over the ranges the laws use.
#include "demc/hd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {
double rel(double a, double b) { return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300); }
}

TEST(DetMath, LogExpPowMatchLibmTo1e15)
{
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  double worst_log = 0, worst_exp = 0, worst_pow = 0;
  for (int k = 0; k < 200000; k++) {
    const double x = std::exp(u(g));
    worst_log = std::fmax(worst_log, std::fabs(demc::det_log(x) - std::log(x)) / std::fmax(1.0, std::fabs(std::log(x))));
    const double y = u(g) * 20.0;
    worst_exp = std::fmax(worst_exp, rel(demc::det_exp(y), std::exp(y)));
    const double s = std::fmod(std::fabs(u(g)), 1.0), a = std::fmod(std::fabs(u(g)), 1.0);
    if (s > 0) worst_pow = std::fmax(worst_pow, rel(demc::det_pow(s, a), std::pow(s, a)));
  }
  // a few ulp: argument reduction and the series' rounding (not correctly rounded, but the same
  // operations on both sides)
  EXPECT_LT(worst_log, 2e-15);
  EXPECT_LT(worst_exp, 2e-13);    // relative error grows with |y| (|y| up to 600 here)
  EXPECT_LT(worst_pow, 4e-15);
  EXPECT_EQ(demc::det_pow(0.0, 0.4), 0.0);
  EXPECT_EQ(demc::det_pow(1.0, 0.4), 1.0);
  EXPECT_EQ(demc::det_pow(0.3, 0.0), 1.0);
  EXPECT_TRUE(std::isinf(demc::det_log(0.0)));
}

TEST(DetMath, SinCosMatchLibm)
{
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  double worst = 0;
  for (int k = 0; k < 200000; k++) {
    const double x = u(g) * (k % 2 ? 1.0 : 1e-3);
    worst = std::fmax(worst, std::fabs(demc::det_sin(x) - std::sin(x)));
    worst = std::fmax(worst, std::fabs(demc::det_cos(x) - std::cos(x)));
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(demc::det_sin(0.0), 0.0);
  EXPECT_EQ(demc::det_cos(0.0), 1.0);
  EXPECT_NEAR(demc::det_sin(1e-8), 1e-8, 1e-24);
}
