// Dense isotropic polydisperse packing by collective rearrangement:
//   1. random insertion at reduced radii of spheres for a fill fraction just below jamming,
//   2. radius growth to full size while a FIRE minimiser removes the soft (harmonic) overlaps,
//   3. while the assembly stays jammed, random spheres are taken out (unbiased in size) in
//      proportion to the residual mean overlap,
//   4. it stops when no overlap is left (radii inflated by a small margin during relaxation),
//      with a strict clean-up that removes any sphere still overlapping after max_iterations.
// The relaxation itself is in relax.h.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "distribution.h"
#include "shapes.h"
#include "sphere.h"

namespace dem_specimen {

struct PackingParams {
  Container container;
  RadiusDistribution radii;
  std::uint64_t seed = 1;
  std::vector<Sphere> obstacles;  // fixed spheres (rebar DEs): concrete is pushed away from them
  double excluded_volume = 0;     // volume the obstacles take away from the concrete
  double obstacle_area = 0;       // their surface, which acts as wall
  double phi_init = 0;            // solid fraction of the free volume inserted (0: auto_fill)
  double fill_margin = 0.008;     // auto_fill: how far below the estimated jamming fraction
  double grow_from = 0.7;         // initial radius factor
  long grow_iterations = 100;     // iterations to grow the radii to full size
  long check_interval = 150;      // iterations between jamming checks
  double removal_gain = 2.0;      // first guess: removed = gain * 3 * mean relative overlap * N
  double overshoot = 1.1;         // remove a little more than estimated, to unjam
  double jam_ratio = 0.6;         // jammed when the energy fell by less than this per check
  double dt_max = 0.3;            // FIRE largest time step (units of sqrt(m/k))
  double inflate = 1e-3;          // relative radius margin used while relaxing
  double skin = 0.8;              // Verlet skin, in units of the minimum radius
  long max_iterations = 200000;
  std::function<void(const std::string&)> log;  // progress messages (may be empty)
};

struct PackingResult {
  std::vector<Sphere> spheres;  // the concrete spheres, in memory (cell) order
  long inserted = 0;            // spheres inserted initially
  long removed_relax = 0;       // taken out while jammed
  long removed_strict = 0;      // taken out by the strict clean-up
  long iterations = 0;
  long rebuilds = 0;
  bool converged = false;  // overlaps vanished within max_iterations
  double seconds = 0;
};

// Spheres are inserted until their volume reaches phi_init of the free volume. If they jam
// before the overlaps vanish, random spheres are removed, so the result is at most phi_init.
PackingResult pack(const PackingParams& p);  // throws std::invalid_argument on impossible input

// default phi_init: estimated jamming fraction of the container (bulk value from the
// polydispersity, less the wall effect), less fill_margin
double auto_fill(const PackingParams& p);

}  // namespace dem_specimen
