#include "stats.h"

#include <algorithm>
#include <cmath>

#include "cellgrid.h"

namespace dem_specimen {

namespace {
const double kPi = 3.14159265358979323846;

double max_radius(const std::vector<Sphere>& s) {
  double m = 0;
  for (const Sphere& p : s) m = std::max(m, p.r);
  return m;
}

// grid over the container (plus a little room) with cells of edge h
void grid_for(CellGrid& g, const std::vector<Sphere>& s, const Container& c, double h) {
  double lo[3], hi[3];
  c.bounds(lo, hi);
  g.build(s.data(), s.size(), lo, hi, h);
}
}  // namespace

RadiusStats radius_stats(const std::vector<Sphere>& s) {
  RadiusStats st;
  st.n = static_cast<long>(s.size());
  if (s.empty()) return st;
  st.min = 1e300;
  double sum = 0, sum2 = 0, sum3 = 0;
  for (const Sphere& p : s) {
    st.min = std::min(st.min, p.r);
    st.max = std::max(st.max, p.r);
    sum += p.r, sum2 += p.r * p.r, sum3 += p.r * p.r * p.r;
  }
  st.mean = sum / st.n;
  st.stddev = std::sqrt(std::max(0.0, sum2 / st.n - st.mean * st.mean));
  st.r3_mean = sum3 / st.n;
  return st;
}

double total_volume(const std::vector<Sphere>& s) {
  double v = 0;
  for (const Sphere& p : s) v += p.r * p.r * p.r;
  return 4.0 / 3.0 * kPi * v;
}

double solid_fraction(const std::vector<Sphere>& s, const Container& c) {
  return total_volume(s) / c.volume();
}

double interior_volume(const Container& c, double d) {
  auto pos = [](double v) { return v > 0 ? v : 0.0; };
  switch (c.kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab:
      return pos(c.lx - 2 * d) * pos(c.ly - 2 * d) * pos(c.lz - 2 * d);
    case ShapeKind::Cylinder:
      return kPi * pos(c.radius - d) * pos(c.radius - d) * pos(c.height - 2 * d);
    default:
      return 4.0 / 3.0 * kPi * pos(c.radius - d) * pos(c.radius - d) * pos(c.radius - d);
  }
}

double interior_solid_fraction(const std::vector<Sphere>& s, const Container& c, double d) {
  const double vi = interior_volume(c, d);
  if (vi <= 0) return 0;
  double v = 0;
  for (const Sphere& p : s)
    if (c.depth(p.x, p.y, p.z) >= d) v += 4.0 / 3.0 * kPi * p.r * p.r * p.r;
  return v / vi;
}

OverlapStats overlaps(const std::vector<Sphere>& conc, const std::vector<Sphere>& steel,
                      const Container& c) {
  OverlapStats o;
  std::vector<Sphere> all(conc);
  all.insert(all.end(), steel.begin(), steel.end());
  const std::size_t nc = conc.size();
  CellGrid g;
  grid_for(g, all, c, 2 * max_radius(all));
  const auto& ord = g.order();
  g.for_each_pair([&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t i = ord[a], j = ord[b];
    const bool si = i >= nc, sj = j >= nc;
    if (si && sj) return;
    const Sphere &A = all[i], &B = all[j];
    const double dx = B.x - A.x, dy = B.y - A.y, dz = B.z - A.z;
    const double sig = A.r + B.r, d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= sig * sig) return;
    const double ov = sig - std::sqrt(d2);
    if (si || sj) {
      o.max_cs = std::max(o.max_cs, ov);
      o.n_cs += ov > 0;
    } else {
      o.max_cc = std::max(o.max_cc, ov);
      o.n_cc += ov > 0;
    }
  });
  for (const Sphere& p : conc) o.max_wall = std::max(o.max_wall, p.r - c.depth(p.x, p.y, p.z));
  return o;
}

void symmetric_eigenvalues(const double in[3][3], double eig[3]) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = 0.5 * (in[i][j] + in[j][i]);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        const double th = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        const double t = (th >= 0 ? 1 : -1) / (std::fabs(th) + std::sqrt(th * th + 1));
        const double cs = 1 / std::sqrt(t * t + 1), sn = t * cs;
        for (int k = 0; k < 3; ++k) {  // A <- J^T A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = cs * akp - sn * akq;
          a[k][q] = sn * akp + cs * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = cs * apk - sn * aqk;
          a[q][k] = sn * apk + cs * aqk;
        }
      }
  }
  for (int i = 0; i < 3; ++i) eig[i] = a[i][i];
  std::sort(eig, eig + 3);
}

Fabric fabric(const std::vector<Sphere>& s, const Container& c, double depth, double gap_tol) {
  Fabric fb;
  std::vector<unsigned char> in(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    in[i] = c.depth(s[i].x, s[i].y, s[i].z) >= depth;
    fb.spheres += in[i];
  }
  CellGrid g;
  grid_for(g, s, c, 2 * max_radius(s) + gap_tol);
  const auto& ord = g.order();
  double t[3][3] = {};
  g.for_each_pair([&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t i = ord[a], j = ord[b];
    if (!in[i] || !in[j]) return;
    const double n[3] = {s[j].x - s[i].x, s[j].y - s[i].y, s[j].z - s[i].z};
    const double d = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (d - s[i].r - s[j].r >= gap_tol || d <= 0) return;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) t[p][q] += n[p] * n[q] / (d * d);
    ++fb.contacts;
  });
  if (fb.contacts) {
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) fb.tensor[p][q] = t[p][q] / fb.contacts;
    symmetric_eigenvalues(fb.tensor, fb.eig);
    fb.anisotropy = (fb.eig[2] - fb.eig[0]) / fb.eig[2];
  }
  if (fb.spheres) fb.coordination = 2.0 * fb.contacts / fb.spheres;
  return fb;
}

LinkTable::LinkTable(const std::vector<Sphere>& s, const Container& c, double depth, double cap)
    : cap_(cap) {
  n_ = static_cast<long>(s.size());
  std::vector<unsigned char> in(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    in[i] = c.depth(s[i].x, s[i].y, s[i].z) >= depth;
    n_int_ += in[i];
  }
  CellGrid g;
  grid_for(g, s, c, 2 * cap * max_radius(s));
  const auto& ord = g.order();
  g.for_each_pair([&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t i = ord[a], j = ord[b];
    const double dx = s[j].x - s[i].x, dy = s[j].y - s[i].y, dz = s[j].z - s[i].z;
    const double ratio = std::sqrt(dx * dx + dy * dy + dz * dz) / (s[i].r + s[j].r);
    if (ratio > cap) return;
    all_.push_back(ratio);
    if (in[i]) bulk_.push_back(ratio);
    if (in[j]) bulk_.push_back(ratio);
  });
  std::sort(all_.begin(), all_.end());
  std::sort(bulk_.begin(), bulk_.end());
}

LinkStats LinkTable::at(double gamma) const {
  LinkStats ls;
  ls.gamma = gamma;
  ls.n = n_;
  ls.n_interior = n_int_;
  ls.pairs = std::upper_bound(all_.begin(), all_.end(), gamma) - all_.begin();
  const long nb = std::upper_bound(bulk_.begin(), bulk_.end(), gamma) - bulk_.begin();
  ls.overall = n_ ? 2.0 * ls.pairs / n_ : 0;
  ls.bulk = n_int_ ? static_cast<double>(nb) / n_int_ : std::nan("");  // null in the report
  return ls;
}

double LinkTable::choose(double target, bool bulk) const {
  const std::vector<double>& v = bulk ? bulk_ : all_;
  const double per = bulk ? static_cast<double>(n_int_) : 0.5 * n_;  // entries per unit mean
  if (per <= 0) return 0;
  long k = static_cast<long>(std::ceil(target * per - 1e-9));  // entries needed
  if (k < 1) k = 1;
  if (k >= static_cast<long>(v.size())) return 0;  // cap too small (need one entry beyond)
  // equal ratios (a pair counted at both ends) share a value: step over them
  double lo = v[k - 1];
  std::size_t next = std::upper_bound(v.begin(), v.end(), lo) - v.begin();
  if (next >= v.size()) return 0;
  return 0.5 * (lo + v[next]);
}

}  // namespace dem_specimen
