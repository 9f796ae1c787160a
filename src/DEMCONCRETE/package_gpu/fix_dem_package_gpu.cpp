/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#include "fix_dem_package_gpu.h"

#include "error.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

FixDEMPackageGPU::FixDEMPackageGPU(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ngpu(0.0), deterministic(1.0), neigh(1.0), graph(1.0)
{
#ifndef DEMC_HAVE_CUDA
  error->all(FLERR,
             "Package gpu: DEMCONCRETE was built without CUDA (DEM_ENABLE_CUDA=off or no nvcc), "
             "so -sf gpu / package gpu are not available; rebuild with CUDA or run on the CPU");
#endif
  if (narg < 4)
    error->all(FLERR, "Package gpu: usage package gpu Ngpu [deterministic yes|no] [neigh yes|no] "
               "[graph yes|no]");
  const int n = utils::inumeric(FLERR, arg[3], false, lmp);
  if (n < 0) error->all(FLERR, "Package gpu: Ngpu must be >= 0 (0: all devices), got {}", arg[3]);
  ngpu = n;
  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    double *dest = key == "deterministic" ? &deterministic
        : key == "neigh"                  ? &neigh
        : key == "graph"                  ? &graph
                                          : nullptr;
    if (!dest)
      error->all(FLERR,
                 "Package gpu: unknown keyword {}; DEMCONCRETE's GPU step takes package gpu "
                 "Ngpu [deterministic yes|no] [neigh yes|no] [graph yes|no]",
                 key);
    if (iarg + 1 >= narg) error->all(FLERR, "Package gpu: {} needs yes or no", key);
    const std::string val = arg[iarg + 1];
    if (val == "yes" || val == "on" || val == "true")
      *dest = 1.0;
    else if (val == "no" || val == "off" || val == "false")
      *dest = 0.0;
    else
      error->all(FLERR, "Package gpu: {} must be yes or no, got {}", key, val);
  }
}

void *FixDEMPackageGPU::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "dem/ngpu") == 0) return &ngpu;
  if (strcmp(name, "dem/deterministic") == 0) return &deterministic;
  if (strcmp(name, "dem/neigh") == 0) return &neigh;
  if (strcmp(name, "dem/graph") == 0) return &graph;
  return nullptr;
}
