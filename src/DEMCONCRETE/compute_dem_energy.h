/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dem/energy,ComputeDEMEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_DEM_ENERGY_H
#define LMP_COMPUTE_DEM_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

// Energy audit [J]: 1 elastic in links, 2 elastic in contacts, 3 dissipated by softening and
// breakage, 4 by friction, 5 by damping, 6 translational kinetic, 7 rotational kinetic,
// 8 plastic work in steel links, 9 total (sum of 1-8). Without external work the total is
// conserved.
class ComputeDEMEnergy : public Compute {
 public:
  ComputeDEMEnergy(class LAMMPS *, int, char **);
  ~ComputeDEMEnergy() override;
  void init() override;
  void compute_vector() override;

 private:
  int acc_index;
};

}    // namespace LAMMPS_NS

#endif
#endif
