#include "distribution.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dem_specimen {

RadiusDistribution RadiusDistribution::uniform(double rmin, double rmax) {
  if (!(rmin > 0) || !(rmax >= rmin)) throw std::invalid_argument("need 0 < rmin <= rmax");
  RadiusDistribution d;
  d.seg_.push_back({rmin, rmax, 1.0, false});
  std::ostringstream os;
  os << "uniform " << rmin << " " << rmax;
  d.desc_ = os.str();
  d.finish();
  return d;
}

RadiusDistribution RadiusDistribution::curve(std::vector<std::pair<double, double>> pts,
                                             PsdBasis basis) {
  if (pts.size() < 2)
    throw std::invalid_argument("size-distribution curve needs at least 2 points");
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!(pts[i].first > 0))
      throw std::invalid_argument("radius must be > 0 in size-distribution curve");
    if (!(pts[i].second >= 0)) throw std::invalid_argument("passing fraction must be >= 0");
    if (i && !(pts[i].first > pts[i - 1].first))
      throw std::invalid_argument("radii of the size-distribution curve must increase strictly");
    if (i && pts[i].second < pts[i - 1].second)
      throw std::invalid_argument("passing fractions must not decrease");
  }
  const double f0 = pts.front().second, f1 = pts.back().second;
  if (!(f1 > f0)) throw std::invalid_argument("passing fraction must rise along the curve");
  RadiusDistribution d;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double a = pts[i].first, b = pts[i + 1].first;
    const double dF = (pts[i + 1].second - pts[i].second) / (f1 - f0);
    if (dF <= 0) continue;
    if (basis == PsdBasis::Number) {
      d.seg_.push_back({a, b, dF, false});
    } else {
      // volume density dF/(b-a) = n(r) r^3 up to a constant: number weight = dF/(b-a) * int r^-3
      d.seg_.push_back({a, b, dF / (b - a) * 0.5 * (1 / (a * a) - 1 / (b * b)), true});
    }
  }
  std::ostringstream os;
  os << "curve (" << (basis == PsdBasis::Volume ? "volume" : "number") << " basis, " << pts.size()
     << " points)";
  d.desc_ = os.str();
  d.finish();
  return d;
}

RadiusDistribution RadiusDistribution::curve_file(const std::string& path, PsdBasis basis) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read size-distribution file '" + path + "'");
  std::vector<std::pair<double, double>> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (auto p = line.find('#'); p != std::string::npos) line.erase(p);
    std::istringstream ls(line);
    double r, f;
    if (!(ls >> r)) continue;  // blank line
    std::string rest;
    if (!(ls >> f) || (ls >> rest))
      throw std::invalid_argument("'" + path + "' line " + std::to_string(lineno) +
                                  ": expected 'radius passing_fraction'");
    pts.emplace_back(r, f);
  }
  try {
    return curve(pts, basis);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("'" + path + "': " + e.what());
  }
}

void RadiusDistribution::finish() {
  double tot = 0;
  for (auto& s : seg_) tot += s.weight;
  cum_.clear();
  double c = 0;
  for (auto& s : seg_) cum_.push_back(c += s.weight / tot);
  cum_.back() = 1.0;
  rmin_ = seg_.front().a;
  rmax_ = seg_.back().b;
}

double RadiusDistribution::sample(Rng& rng) const {
  const double u = rng.uniform();
  size_t k = std::upper_bound(cum_.begin(), cum_.end(), u) - cum_.begin();
  if (k >= seg_.size()) k = seg_.size() - 1;
  const Segment& s = seg_[k];
  const double v = rng.uniform();
  if (!s.inv_cube) return s.a + v * (s.b - s.a);
  // inverse CDF of r^-3 on [a, b]
  const double ia = 1 / (s.a * s.a), ib = 1 / (s.b * s.b);
  return 1 / std::sqrt(ia - v * (ia - ib));
}

namespace {
// integer power by multiplication: exact IEEE arithmetic, no libm (same bits everywhere)
double ipow(double x, int k) {
  double r = 1;
  while (k-- > 0) r *= x;
  return r;
}
}  // namespace

double RadiusDistribution::moment(int k) const {
  double m = 0, prev = 0;
  for (size_t i = 0; i < seg_.size(); ++i) {
    const Segment& s = seg_[i];
    const double w = cum_[i] - prev, a = s.a, b = s.b;
    prev = cum_[i];
    double mk;
    if (b <= a) {
      mk = ipow(a, k);  // monodisperse
    } else if (!s.inv_cube) {
      mk = (ipow(b, k + 1) - ipow(a, k + 1)) / ((k + 1) * (b - a));
    } else {  // number density ~ r^-3 on [a, b]
      const double z = 0.5 * (1 / (a * a) - 1 / (b * b));
      mk = k == 1 ? (1 / a - 1 / b) / z : k == 2 ? std::log(b / a) / z : (b - a) / z;
    }
    m += w * mk;
  }
  return m;
}

double RadiusDistribution::polydispersity() const {
  const double m1 = moment(1), m2 = moment(2);
  return std::sqrt(std::max(0.0, m2 - m1 * m1)) / m1;
}

double RadiusDistribution::skewness() const {
  const double m1 = moment(1), m2 = moment(2), m3 = moment(3);
  const double var = m2 - m1 * m1;
  if (var <= 0) return 0;
  return (m3 - 3 * m1 * m2 + 2 * m1 * m1 * m1) / (var * std::sqrt(var));
}

std::string RadiusDistribution::describe() const { return desc_; }

}  // namespace dem_specimen
