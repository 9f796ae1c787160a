/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   Registered only when LAMMPS's own GPU package is not part of the build.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(GPU,FixDEMPackageGPU);
// clang-format on
#else

#ifndef LMP_FIX_DEM_PACKAGE_GPU_H
#define LMP_FIX_DEM_PACKAGE_GPU_H

#include "fix.h"

namespace LAMMPS_NS {

// "package gpu Ngpu [deterministic yes|no] [neigh yes|no] [graph yes|no]" (also made by
// -sf gpu / -pk gpu): the settings of run style verlet/gpu, the device-resident step.
class FixDEMPackageGPU : public Fix {
 public:
  FixDEMPackageGPU(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void *extract(const char *, int &) override;

 private:
  double ngpu;             // devices per node to use (0: all visible)
  double deterministic;    // 1: per-DE gather in CPU order (bit-reproducible), 0: atomics
  double neigh;            // 1: contact detection on the device (one rank, no ghosts)
  double graph;            // 1: the step's kernels replayed from CUDA graphs
};

}    // namespace LAMMPS_NS

#endif
#endif
