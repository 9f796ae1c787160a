#include "packing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "relax.h"
#include "rng.h"

namespace dem_specimen {

namespace {

const double kPi = 3.14159265358979323846;

void say(const PackingParams& p, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void say(const PackingParams& p, const char* fmt, ...) {
  if (!p.log) return;
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  p.log(buf);
}

}  // namespace

double auto_fill(const PackingParams& p) {
  // bulk jamming fraction of this protocol: the polydisperse random-close-packing trend
  // (Desmond & Weeks 2014: 0.634 + 0.0658 d + 0.0857 S d^2, d = std/mean, S = skewness)
  // shifted by -0.009 (fast growth gives looser jammed states; measured 0.637 at d = 0.19),
  const double d = p.radii.polydispersity(), S = p.radii.skewness();
  const double bulk = 0.625 + 0.0658 * d + 0.0857 * S * d * d;
  // less the wall deficit: a layer of about 0.31 mean radii over the walls (measured on
  // boxes of 6k to 1M spheres), and a margin below jamming: relaxation slows down sharply
  // as the jamming point is approached
  const double vfree = p.container.volume() - p.excluded_volume;
  const double wall = 0.31 * p.radii.mean_radius() * (p.container.area() + p.obstacle_area) / vfree;
  return std::max(0.3, bulk * (1 - wall) - p.fill_margin);
}

PackingResult pack(const PackingParams& p) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  const Container& box = p.container;
  const double rmin = p.radii.rmin(), rmax = p.radii.rmax();
  if (!(rmin > 0)) throw std::invalid_argument("radius distribution is not set");
  double rmax_all = rmax;
  for (const Sphere& o : p.obstacles) rmax_all = std::max(rmax_all, o.r);
  const double rmean = p.radii.mean_radius();
  Relaxer eng(box, rmin, rmean, rmax_all, p.skin);
  for (const Sphere& o : p.obstacles) eng.add(o, true);

  // 1. random insertion: enough spheres for phi_init of the free volume
  const double vfree = box.volume() - p.excluded_volume;
  if (!(vfree > 0)) throw std::invalid_argument("the rebars fill the whole container");
  const double fill = p.phi_init > 0 ? p.phi_init : auto_fill(p);
  Rng rr(stream_seed(p.seed, 1)), rx(stream_seed(p.seed, 2)), rdel(stream_seed(p.seed, 3));
  double vol = 0;
  PackingResult res;
  while (vol < fill * vfree) {
    const double r = p.radii.sample(rr);
    double c[3];
    if (!box.random_centre(rx, r, c))
      throw std::invalid_argument("container too small for radius " + std::to_string(r));
    eng.add({c[0], c[1], c[2], r}, false);
    vol += 4.0 / 3.0 * kPi * r * r * r;
    if (++res.inserted > 200000000L) throw std::invalid_argument("more than 2e8 spheres requested");
  }
  say(p, "inserted %ld spheres (solid fraction %.4f of the free volume)", res.inserted, fill);

  // 2. growth from grow_from to full size, relaxing all the way, then relaxation until no
  //    overlap is left
  Fire fire;
  fire.dtmax = p.dt_max;
  fire.reset();
  // linear growth schedule: plain arithmetic, so the same bits with any maths library
  const double s0 = std::min(1.0, p.grow_from);
  eng.s = s0;
  eng.infl = 1 + p.inflate;
  eng.rebuild();
  double maxdisp = 0, e_check = -1, t_rebuild = 0;
  double gain = p.removal_gain, last_frac = 0, last_eps = 0;
  long it = 0, since_check = 0;
  for (; it < p.max_iterations; ++it) {
    if (eng.need_rebuild(maxdisp)) {
      const auto t0 = Clock::now();
      eng.rebuild();
      t_rebuild += std::chrono::duration<double>(Clock::now() - t0).count();
      maxdisp = 0;
    }
    // exact overlaps every few iterations (a sqrt per pair, kept out of most iterations)
    const bool exact = eng.s >= 1 && (it % 8 == 0 || since_check + 1 >= p.check_interval);
    ForceSums fs;
    const Relaxer::Power pw = eng.forces(fs, exact);
    if (exact && fs.max_overlap <= 0 && fs.max_wall <= 0) {
      res.converged = true;  // true radii: no overlap, inside the walls
      break;
    }
    maxdisp = eng.move(pw, fire);
    if (eng.s < 1) {
      eng.s = it + 1 >= p.grow_iterations
                  ? 1.0
                  : std::min(1.0, s0 + (1 - s0) * static_cast<double>(it + 1) / p.grow_iterations);
      continue;
    }
    if (++since_check < p.check_interval) continue;
    since_check = 0;
    const double eps = fs.n_overlap ? fs.sum_rel / fs.n_overlap : 0;
    const bool jammed = e_check > 0 && fs.energy > p.jam_ratio * e_check;
    say(p, "iteration %ld: %zu spheres, %ld overlaps (mean %.2e, max %.2e Rmean), wall %.2e%s", it,
        eng.size() - p.obstacles.size(), fs.n_overlap, eps, fs.max_overlap / rmean,
        fs.max_wall / rmean, jammed ? ", jammed" : "");
    e_check = fs.energy;
    if (!jammed) continue;

    // 3. jammed with overlaps: take out random mobile spheres for the excess volume.
    //    The gain is learnt from the last removal: removed = 3 gain (eps_before - eps_now).
    std::vector<std::uint32_t> mob;
    for (std::size_t i = 0; i < eng.size(); ++i)
      if (!eng.fixed[i]) mob.push_back(static_cast<std::uint32_t>(i));
    std::vector<unsigned char> gone(eng.size(), 0);
    long nrem = 0;
    if (fs.n_overlap > 0 && 100 * fs.n_overlap <= static_cast<long>(mob.size())) {
      // a few overlaps left that relaxation cannot undo (spheres wedged between fixed rebar
      // DEs): take out the mobile sphere of each overlapping pair. Random removal cannot help
      // there (eps, a mean over the overlapping pairs, stays put), and removed about 10 % of
      // the spheres per jam until almost none were left.
      eng.for_each_listed_pair([&](std::size_t a, std::uint32_t c) {
        const Sphere &A = eng.b[a], &C = eng.b[c];
        const double dx = C.x - A.x, dy = C.y - A.y, dz = C.z - A.z;
        const double sig = A.r + C.r;  // true radii, as the count of overlaps
        if (dx * dx + dy * dy + dz * dz >= sig * sig || gone[a] || gone[c]) return;
        if (eng.fixed[a] && eng.fixed[c]) return;
        gone[eng.fixed[a] ? c : a] = 1;
        ++nrem;
      });
      say(p, "removed the %ld mobile spheres of %ld overlapping pairs", nrem, fs.n_overlap);
    }
    if (nrem == 0) {
      if (last_frac > 0 && last_eps > 1.05 * eps)
        gain = std::min(5.0, std::max(0.5, last_frac / (3 * (last_eps - eps))));
      nrem = std::lround(gain * p.overshoot * 3 * eps * mob.size());
      nrem = std::max(1L, std::min(nrem, static_cast<long>(mob.size() / 10 + 1)));
      for (long k = 0; k < nrem; ++k) {  // partial Fisher-Yates
        const std::size_t j = k + rdel.below(mob.size() - k);
        std::swap(mob[k], mob[j]);
        gone[mob[k]] = 1;
      }
    }
    eng.remove(gone);
    res.removed_relax += nrem;
    last_frac = static_cast<double>(nrem) / mob.size();
    last_eps = eps;
    for (auto& vi : eng.v) vi = {0, 0, 0};
    fire.reset();
    e_check = -1;
    eng.rebuild();
    maxdisp = 0;
  }
  res.iterations = it;

  // 4. strict clean-up if the iterations ran out: whatever still overlaps (or pokes through
  //    a wall) at its true radius goes
  if (!res.converged) {
    eng.s = 1;
    eng.infl = 1;
    eng.rebuild();
    std::vector<unsigned char> gone(eng.size(), 0);
    eng.for_each_listed_pair([&](std::size_t a, std::uint32_t c) {
      const Sphere &A = eng.b[a], &C = eng.b[c];
      const double dx = C.x - A.x, dy = C.y - A.y, dz = C.z - A.z;
      const double sig = A.r + C.r;
      if (dx * dx + dy * dy + dz * dz >= sig * sig || gone[a] || gone[c]) return;
      gone[eng.fixed[a] ? c : a] = 1;
    });
    for (std::size_t i = 0; i < eng.size(); ++i)
      if (!eng.fixed[i] && box.depth(eng.b[i].x, eng.b[i].y, eng.b[i].z) < eng.b[i].r) gone[i] = 1;
    for (unsigned char g : gone) res.removed_strict += g;
    eng.remove(gone);
  }
  res.rebuilds = eng.rebuilds;
  res.spheres.reserve(eng.size());
  for (std::size_t i = 0; i < eng.size(); ++i)
    if (!eng.fixed[i]) res.spheres.push_back(eng.b[i]);
  res.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  say(p,
      "packing: %zu spheres, %ld iterations, %ld list rebuilds (%.2f s of %.2f s), removed %ld "
      "jammed + %ld strict",
      res.spheres.size(), res.iterations, res.rebuilds, t_rebuild, res.seconds, res.removed_relax,
      res.removed_strict);
  return res;
}

}  // namespace dem_specimen
