/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dem/links,ComputeDEMLinks);
// clang-format on
#else

#ifndef LMP_COMPUTE_DEM_LINKS_H
#define LMP_COMPUTE_DEM_LINKS_H

#include "compute.h"

namespace LAMMPS_NS {

// Global link statistics: 1 intact, 2 softening, 3 frictional remnants, 4 broken in tension,
// 5 broken in shear, 6 remnants separated (4-6 cumulative since creation), 7 active contacts.
class ComputeDEMLinks : public Compute {
 public:
  ComputeDEMLinks(class LAMMPS *, int, char **);
  ~ComputeDEMLinks() override;
  void init() override;
  void compute_vector() override;

 private:
  int acc_index;
};

}    // namespace LAMMPS_NS

#endif
#endif
