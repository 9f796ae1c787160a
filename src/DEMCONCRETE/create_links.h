/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(create_links,CreateLinks);
// clang-format on
#else

#ifndef LMP_CREATE_LINKS_H
#define LMP_CREATE_LINKS_H

#include "command.h"

#include <vector>

namespace LAMMPS_NS {

// Initial cohesive links between all DE pairs of two groups with D <= gamma (Ri + Rj); the link
// (bond) type follows the two DEs' atom types (materials). Stores D0 and S_int in the link
// history so that the initial state is force-free.
class CreateLinks : public Command {
 public:
  CreateLinks(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  std::vector<int> type_map;    // (ntypes+1)^2 -> bond type, 0: none given
  std::vector<char> chain_map;  // (ntypes+1)^2 -> 1: link only consecutive DEs of a bar
};

}    // namespace LAMMPS_NS

#endif
#endif
