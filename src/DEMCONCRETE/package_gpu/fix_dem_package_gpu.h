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

// "package gpu Ngpu [deterministic yes|no]" (also made by -sf gpu / -pk gpu): the settings of
// run style verlet/gpu, the device-resident DEMCONCRETE step.
class FixDEMPackageGPU : public Fix {
 public:
  FixDEMPackageGPU(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void *extract(const char *, int &) override;

 private:
  double ngpu;             // devices per node to use (0: all visible)
  double deterministic;    // 1: per-DE gather in CPU order (bit-reproducible), 0: atomics
};

}    // namespace LAMMPS_NS

#endif
#endif
