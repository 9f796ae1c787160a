/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(dem/info,DemInfo);
// clang-format on
#else

#ifndef LMP_DEM_INFO_H
#define LMP_DEM_INFO_H

#include "command.h"

namespace LAMMPS_NS {

// Prints the DEMCONCRETE version, whether CUDA support is compiled in, and the visible devices.
class DemInfo : public Command {
 public:
  DemInfo(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
