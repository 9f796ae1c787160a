// Containers the spheres are packed into. A sphere of radius r is inside when its centre
// lies at least r from every wall (depth(centre) >= r).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "rng.h"

namespace dem_specimen {

enum class ShapeKind { Box, Slab, Cylinder, Sphere };

inline double max3(double a, double b, double c) {
  const double m = a > b ? a : b;
  return m > c ? m : c;
}

struct Container {
  ShapeKind kind = ShapeKind::Box;
  // Box/Slab: lower corner origin, edges lx ly lz.
  // Cylinder: axis z through origin (x, y), z from origin z to origin z + height.
  // Sphere: centre origin.
  double lx = 0, ly = 0, lz = 0;
  double radius = 0, height = 0;
  double origin[3] = {0, 0, 0};

  // name: box | slab | cylinder | sphere; size: lx ly lz | diameter height | diameter
  static Container make(const std::string& name, const std::vector<double>& size,
                        const double origin[3]);  // throws std::invalid_argument
  const char* name() const;
  double volume() const;
  double area() const;  // wall area
  void bounds(double lo[3], double hi[3]) const;
  // distance from a point inside to the nearest wall (negative outside)
  double depth(double x, double y, double z) const;
  // a uniformly random centre for a sphere of radius r (inside, depth >= r); false if r too big
  bool random_centre(Rng& rng, double r, double c[3]) const;
  // wall reaction on a sphere (x, r): adds the penetration vector (pointing inwards) to f
  // and returns the largest penetration (<= 0 when the sphere is inside)
  double wall_push(const double x[3], double r, double f[3]) const {
    if (kind == ShapeKind::Box || kind == ShapeKind::Slab) {
      const double len[3] = {lx, ly, lz};
      double pmax = -1e300;
      for (int d = 0; d < 3; ++d) {
        const double plo = r - (x[d] - origin[d]);
        const double phi = r - (origin[d] + len[d] - x[d]);
        if (plo > 0) f[d] += plo;
        if (phi > 0) f[d] -= phi;
        pmax = max3(pmax, plo, phi);
      }
      return pmax;
    }
    if (kind == ShapeKind::Cylinder) {
      const double dx = x[0] - origin[0], dy = x[1] - origin[1];
      const double rho = std::sqrt(dx * dx + dy * dy);
      const double pr = rho + r - radius;
      if (pr > 0 && rho > 0) {
        f[0] -= pr * dx / rho;
        f[1] -= pr * dy / rho;
      }
      const double plo = r - (x[2] - origin[2]);
      const double phi = r - (origin[2] + height - x[2]);
      if (plo > 0) f[2] += plo;
      if (phi > 0) f[2] -= phi;
      return max3(pr, plo, phi);
    }
    const double dx = x[0] - origin[0], dy = x[1] - origin[1], dz = x[2] - origin[2];
    const double rho = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double p = rho + r - radius;
    if (p > 0 && rho > 0) {
      f[0] -= p * dx / rho;
      f[1] -= p * dy / rho;
      f[2] -= p * dz / rho;
    }
    return p;
  }
};

}  // namespace dem_specimen
