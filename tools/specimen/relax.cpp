#include "relax.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem_specimen {

namespace {
// max(x, lo) without a branch (maxsd), so that the pair loop does not mispredict
inline double max0(double x, double lo) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(x), _mm_set_sd(lo)));
#else
  return x > lo ? x : lo;
#endif
}
}  // namespace

Relaxer::Relaxer(const Container& c, double rmin, double rmean, double rmax, double skin_rel)
    : box_(c), rmax_(rmax), rmean_(rmean), skin_(skin_rel * rmin) {
  box_.bounds(lo_, hi_);
}

void Relaxer::add(const Sphere& sp, bool is_fixed) {
  b.push_back(sp);
  v.push_back({0, 0, 0});
  f.push_back({0, 0, 0});
  fixed.push_back(is_fixed);
  // m ~ r^2 evens out the vibration frequencies of large (many contacts) and small spheres
  invm.push_back(is_fixed ? 0.0 : (rmean_ * rmean_) / (sp.r * sp.r));
}

void Relaxer::rebuild() {
  ++rebuilds;
  const std::size_t n = b.size();
  const double reach = 2 * rmax_ * s * infl + skin_;
  grid_.build(b.data(), n, lo_, hi_, reach);
  permute(grid_.order());
  x0_.resize(n);
  for (std::size_t i = 0; i < n; ++i) x0_[i] = {b[i].x, b[i].y, b[i].z};
  s_build_ = s * infl;
  const double se = s_build_;
  nstart_.resize(n + 1);
  // The later neighbours of a cell come as a few contiguous slot ranges (few, long inner
  // loops). The candidate is always stored and the count advanced by the test, so the
  // ~90 % rejections cost no branch mispredictions.
  std::size_t cnt = 0;
  grid_.for_each_cell([&](const CellGrid::View& cv) {
    std::size_t cand = cv.next_last - cv.first;
    for (int k = 0; k < cv.nrows; ++k) cand += cv.row_last[k] - cv.row_first[k];
    const std::size_t need = cnt + cand * (cv.last - cv.first);
    if (pairs_.size() < need) pairs_.resize(2 * need);
    Pair* out = pairs_.data();
    for (std::uint32_t a = cv.first; a < cv.last; ++a) {
      nstart_[a] = static_cast<std::uint32_t>(cnt);
      const Sphere ba = b[a];
      const bool fa = fixed[a];
      auto test = [&](std::uint32_t j) {
        const double dx = b[j].x - ba.x, dy = b[j].y - ba.y, dz = b[j].z - ba.z;
        const double cut = (ba.r + b[j].r) * se + skin_;
        out[cnt] = {a, j};
        cnt += (dx * dx + dy * dy + dz * dz < cut * cut) & !(fa & fixed[j]);
      };
      for (std::uint32_t j = a + 1; j < cv.next_last; ++j) test(j);
      for (int k = 0; k < cv.nrows; ++k)
        for (std::uint32_t j = cv.row_first[k]; j < cv.row_last[k]; ++j) test(j);
    }
  });
  nstart_[n] = static_cast<std::uint32_t>(cnt);
  npairs_ = cnt;
}

bool Relaxer::need_rebuild(double maxdisp) const {
  return 2 * maxdisp + 2 * rmax_ * (s * infl - s_build_) > skin_;
}

Relaxer::Power Relaxer::forces(ForceSums& fs, bool exact) {
  return exact ? forces_impl<true>(fs) : forces_impl<false>(fs);
}

// Pair forces without sqrt or division, which would sit on the store-to-load chain of the
// scattered forces: f = max(0, c^2 - D^2) / (8 Rmean^2) * (xj - xi), c = inflated Ri + Rj.
// It is a central, conservative repulsion of magnitude ~ (c - D) (c / 2 Rmean)^2 near
// contact (k = 1 for a pair of mean spheres), i.e. a harmonic spring whose stiffness grows
// like the pair size squared (as the masses ~ r^2). Walls: k = 1 on the penetration.
template <bool Exact>
Relaxer::Power Relaxer::forces_impl(ForceSums& fs) {
  const std::size_t n = b.size();
  const Sphere* B = b.data();
  Vec3* F = f.data();
  const Pair* P = pairs_.data();
  const double se = s * infl, sm = s * (infl - 1), w = 1 / (8 * rmean_ * rmean_);
  double energy = 0, ew = 0, wmax = -1e300, maxov = -1e300, sumov = 0;
  long nov = 0;
  Power pw;
  // blocks of spheres: first the flat run of their pairs (one long loop, no per-sphere
  // loop exits to mispredict), then walls and FIRE sums for the block, whose forces are
  // complete by then (pairs are sorted by their first sphere) and still in cache
  const std::size_t kBlock = 64;
  for (std::size_t s0 = 0; s0 < n; s0 += kBlock) {
    const std::size_t s1 = std::min(n, s0 + kBlock);
    for (std::size_t k = nstart_[s0], e = nstart_[s1]; k < e; ++k) {
      const std::uint32_t a = P[k].a, c = P[k].c;
      const double dx = B[c].x - B[a].x, dy = B[c].y - B[a].y, dz = B[c].z - B[a].z;
      const double sig = (B[a].r + B[c].r) * s, cut = sig * infl;
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double t = max0(cut * cut - d2, 0.0);  // branch-free
      const double g = t * w;
      const double gx = g * dx, gy = g * dy, gz = g * dz;
      F[a].x -= gx, F[a].y -= gy, F[a].z -= gz;
      F[c].x += gx, F[c].y += gy, F[c].z += gz;
      energy += t * t;
      if (Exact) {
        const double ov = sig - std::sqrt(d2);
        maxov = std::max(maxov, ov);
        if (ov > 0) sumov += ov, ++nov;
      }
    }
    for (std::size_t a = s0; a < s1; ++a) {
      if (fixed[a]) continue;
      Vec3& fa = F[a];
      const double p[3] = {B[a].x, B[a].y, B[a].z};
      double fw[3] = {0, 0, 0};
      const double pen = box_.wall_push(p, B[a].r * se, fw);
      ew += pen > 0 ? pen * pen : 0.0;
      wmax = std::max(wmax, pen - B[a].r * sm);
      fa.x += fw[0], fa.y += fw[1], fa.z += fw[2];
      const Vec3& va = v[a];
      pw.P += fa.x * va.x + fa.y * va.y + fa.z * va.z;
      pw.F2 += fa.x * fa.x + fa.y * fa.y + fa.z * fa.z;
      pw.V2 += va.x * va.x + va.y * va.y + va.z * va.z;
    }
  }
  fs.energy = energy * w * w + ew;
  fs.max_wall = wmax;
  if (Exact) {
    fs.max_overlap = maxov;
    fs.sum_rel = sumov / (2 * rmean_ * s);
    fs.n_overlap = nov;
  }
  return pw;
}

double Relaxer::move(const Power& pw, Fire& fire) {
  const std::size_t n = b.size();
  double cv = 1, cf = 0;
  if (pw.P > 0) {
    cv = 1 - fire.alpha;
    cf = pw.F2 > 0 ? fire.alpha * std::sqrt(pw.V2 / pw.F2) : 0;
    if (++fire.npos > fire.nmin) {
      fire.dt = std::min(fire.dt * fire.finc, fire.dtmax);
      fire.alpha *= fire.falpha;
    }
  } else {
    cv = 0;
    fire.npos = 0;
    fire.dt *= fire.fdec;
    fire.alpha = fire.alpha0;
  }
  const double dt = fire.dt;
  double maxd2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!fixed[i]) {
      Vec3& vi = v[i];
      const double w = dt * invm[i];
      vi.x = cv * vi.x + cf * f[i].x + w * f[i].x;
      vi.y = cv * vi.y + cf * f[i].y + w * f[i].y;
      vi.z = cv * vi.z + cf * f[i].z + w * f[i].z;
      b[i].x += dt * vi.x, b[i].y += dt * vi.y, b[i].z += dt * vi.z;
      const double dx = b[i].x - x0_[i].x, dy = b[i].y - x0_[i].y, dz = b[i].z - x0_[i].z;
      const double d2 = dx * dx + dy * dy + dz * dz;
      maxd2 = maxd2 > d2 ? maxd2 : d2;
    }
    f[i] = {0, 0, 0};
  }
  return std::sqrt(maxd2);
}

void Relaxer::remove(const std::vector<unsigned char>& gone) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (gone[i]) continue;
    b[k] = b[i], v[k] = v[i], f[k] = f[i], invm[k] = invm[i], fixed[k] = fixed[i];
    ++k;
  }
  b.resize(k), v.resize(k), f.resize(k), invm.resize(k), fixed.resize(k);
}

namespace {
template <class T>
void apply(std::vector<T>& a, const std::vector<std::uint32_t>& ord, std::vector<T>& t) {
  t.resize(a.size());
  for (std::size_t k = 0; k < ord.size(); ++k) t[k] = a[ord[k]];
  a.swap(t);
}
}  // namespace

void Relaxer::permute(const std::vector<std::uint32_t>& ord) {
  apply(b, ord, tb_);
  apply(v, ord, tv_);
  apply(invm, ord, td_);
  apply(fixed, ord, tc_);
  f.assign(b.size(), {0, 0, 0});
}

}  // namespace dem_specimen
