// Radius distributions: uniform in [Rmin, Rmax] (by number) or a piecewise-linear
// cumulative size-distribution curve (radius, passing fraction), by volume (sieve curve) or by
// number.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "rng.h"

namespace dem_specimen {

enum class PsdBasis { Volume, Number };

class RadiusDistribution {
 public:
  RadiusDistribution() = default;
  static RadiusDistribution uniform(double rmin, double rmax);
  // points: (radius, cumulative passing fraction); fractions are normalised by the last one.
  static RadiusDistribution curve(std::vector<std::pair<double, double>> points, PsdBasis basis);
  // file: two numbers a line (radius passing), '#' starts a comment
  static RadiusDistribution curve_file(const std::string& path, PsdBasis basis);

  double sample(Rng& rng) const;
  double rmin() const { return rmin_; }
  double rmax() const { return rmax_; }
  double mean_radius() const { return moment(1); }  // number mean
  double mean_r3() const { return moment(3); }      // number mean of r^3
  double moment(int k) const;                       // number mean of r^k, k = 1, 2, 3
  double polydispersity() const;                    // std / mean of the radius
  double skewness() const;
  std::string describe() const;

 private:
  // one segment [a, b]: number density constant (Number) or proportional to r^-3 (Volume)
  struct Segment {
    double a, b, weight;
    bool inv_cube;
  };
  std::vector<Segment> seg_;
  std::vector<double> cum_;  // cumulative number weights, normalised
  double rmin_ = 0, rmax_ = 0;
  std::string desc_;
  void finish();
};

}  // namespace dem_specimen
