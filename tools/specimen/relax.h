// Soft-sphere relaxation engine of the packer: spheres with a harmonic-like repulsion on
// their (inflated, growing) overlaps and on the container walls, minimised with FIRE
// (Bitzek et al. 2006). Neighbours come from a Verlet list with a skin, built on the cell
// grid; at each rebuild the arrays are re-sorted cell by cell, so that the force loop walks
// memory nearly in order. Fixed spheres (rebar DEs) push but never move.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cellgrid.h"
#include "shapes.h"
#include "sphere.h"

namespace dem_specimen {

struct Vec3 {
  double x, y, z;
};

// FIRE minimiser state; times in units of sqrt(m / k) for a pair of mean spheres
struct Fire {
  double dt0 = 0.1, dtmax = 0.3, finc = 1.1, fdec = 0.5, alpha0 = 0.1, falpha = 0.99;
  int nmin = 5;
  double dt = 0.1, alpha = 0.1;
  int npos = 0;
  void reset() { dt = dt0, alpha = alpha0, npos = 0; }
};

struct ForceSums {
  double energy = 0;    // monitor: sum of squared (inflated) overlaps
  double max_wall = 0;  // largest true wall penetration (<= 0: none)
  // exact pass only (true, not inflated overlaps of the listed pairs):
  double max_overlap = 0;  // largest (<= 0: none)
  double sum_rel = 0;      // sum of the positive ones / (2 Rmean)
  long n_overlap = 0;      // number of positive ones
};

class Relaxer {
 public:
  Relaxer(const Container& c, double rmin, double rmean, double rmax, double skin_rel);

  std::vector<Sphere> b;  // spheres at full (final) radius; slot order after a rebuild
  std::vector<Vec3> v, f;
  std::vector<double> invm;
  std::vector<unsigned char> fixed;
  double s = 1;     // radius factor (growth)
  double infl = 1;  // relative inflation of the radii in the forces
  long rebuilds = 0;

  void add(const Sphere& sp, bool is_fixed);
  std::size_t size() const { return b.size(); }
  void rebuild();  // re-sort and new pair list
  bool need_rebuild(double maxdisp) const;
  // forces, wall forces and FIRE power terms; exact: also the true overlaps (a sqrt a pair)
  struct Power {
    double P = 0, F2 = 0, V2 = 0;
  };
  Power forces(ForceSums& fs, bool exact);
  // FIRE step; returns the largest displacement since the last rebuild
  double move(const Power& pw, Fire& fire);
  void remove(const std::vector<unsigned char>& gone);  // keeps the order of the others
  // slots (a, c) of the listed pairs, a < c
  template <class Fn>
  void for_each_listed_pair(Fn&& fn) const {
    for (std::size_t k = 0; k < npairs_; ++k) fn(pairs_[k].a, pairs_[k].c);
  }

 private:
  struct Pair {
    std::uint32_t a, c;  // a < c in slot order
  };
  template <bool Exact>
  Power forces_impl(ForceSums& fs);
  void permute(const std::vector<std::uint32_t>& ord);

  Container box_;
  double lo_[3], hi_[3];
  double rmax_ = 0, rmean_ = 0, skin_ = 0, s_build_ = 0;
  CellGrid grid_;
  std::vector<Vec3> x0_;               // positions at the last rebuild
  std::vector<std::uint32_t> nstart_;  // first pair of each slot
  std::vector<Pair> pairs_;
  std::size_t npairs_ = 0;
  std::vector<Sphere> tb_;  // scratch for permute
  std::vector<Vec3> tv_;
  std::vector<double> td_;
  std::vector<unsigned char> tc_;
};

}  // namespace dem_specimen
