/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dem/atom,ComputeDEMAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_DEM_ATOM_H
#define LMP_COMPUTE_DEM_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per-DE: 1 damage (fraction of the initial links that are no longer cohesive), 2 intact
// links, 3 initial links, 4 energy dissipated by fracture, 5 by friction, 6 by damping [J].
class ComputeDEMAtom : public Compute {
 public:
  ComputeDEMAtom(class LAMMPS *, int, char **);
  ~ComputeDEMAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax, acc_index;
  double *intact;
};

}    // namespace LAMMPS_NS

#endif
#endif
