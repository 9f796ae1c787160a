// Packing statistics: solid fraction, radius statistics, overlaps, contact fabric tensor,
// mean links per DE for an interaction range gamma, and the gamma giving a target mean.
// "Interior" means sphere centres at least interior_depth from every wall.
#pragma once
#include <cstdint>
#include <vector>

#include "shapes.h"
#include "sphere.h"

namespace dem_specimen {

struct RadiusStats {
  long n = 0;
  double min = 0, max = 0, mean = 0, stddev = 0;
  double r3_mean = 0;  // mean of r^3 (volume-equivalent radius = cbrt(r3_mean))
};
RadiusStats radius_stats(const std::vector<Sphere>& s);

double total_volume(const std::vector<Sphere>& s);
// volume of spheres / container volume (the wall effect is counted)
double solid_fraction(const std::vector<Sphere>& s, const Container& c);
// bulk estimate: volume of the spheres centred in the interior / interior volume
double interior_solid_fraction(const std::vector<Sphere>& s, const Container& c, double depth);
double interior_volume(const Container& c, double depth);

struct OverlapStats {
  double max_cc = 0;        // largest concrete-concrete overlap Ri + Rj - D [m] (0 if none)
  double max_cs = 0;        // largest concrete-steel overlap [m]
  double max_wall = 0;      // largest penetration R - depth of a concrete sphere [m]
  long n_cc = 0, n_cs = 0;  // number of overlapping pairs
};
// steel-steel pairs are not checked (consecutive rebar DEs may overlap by design)
OverlapStats overlaps(const std::vector<Sphere>& concrete, const std::vector<Sphere>& steel,
                      const Container& c);

struct Fabric {
  long contacts = 0;          // interior pairs with gap < gap_tol
  long spheres = 0;           // interior spheres
  double tensor[3][3] = {};   // (1/Nc) sum n n
  double eig[3] = {0, 0, 0};  // ascending
  double anisotropy = 0;      // (eig_max - eig_min) / eig_max
  double coordination = 0;    // 2 contacts / spheres (pairs counted when both are interior)
};
Fabric fabric(const std::vector<Sphere>& s, const Container& c, double interior_depth,
              double gap_tol);

void symmetric_eigenvalues(const double a[3][3], double eig[3]);  // ascending, Jacobi

// Links: pairs with D <= gamma (Ri + Rj). Mean links per DE:
//   overall = 2 N_pairs / N, bulk = (links of interior DEs) / N_interior (NaN if none).
struct LinkStats {
  double gamma = 0;
  double overall = 0, bulk = 0;
  long pairs = 0, n = 0, n_interior = 0;
};

class LinkTable {
 public:
  // all concrete pairs with D / (Ri + Rj) <= gamma_cap
  LinkTable(const std::vector<Sphere>& s, const Container& c, double interior_depth,
            double gamma_cap);
  LinkStats at(double gamma) const;
  // smallest gamma whose mean (bulk or overall) reaches target; returns a value half way
  // to the next pair so that round-off in the user's script cannot change the count.
  // Returns 0 if gamma_cap is too small.
  double choose(double target, bool bulk) const;
  double cap() const { return cap_; }

 private:
  double cap_;
  long n_ = 0, n_int_ = 0;
  std::vector<double> all_;   // sorted ratios of all pairs
  std::vector<double> bulk_;  // sorted ratios, one entry per interior end of a pair
};

}  // namespace dem_specimen
