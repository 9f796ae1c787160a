/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dem/contact,PairDEMContact);
// clang-format on
#else

#ifndef LMP_PAIR_DEM_CONTACT_H
#define LMP_PAIR_DEM_CONTACT_H

#include "demc/contact.h"
#include "pair_gran_hooke_history.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

// Frictional contacts between touching, unlinked DEs (doc/model.rst). Reuses the
// granular pair machinery (size neighbor list, tag-keyed shear history that migrates and is
// restarted by FixNeighHistory); the law is demc::contact_step, shared with the CUDA kernels.
class PairDEMContact : public PairGranHookeHistory {
 public:
  PairDEMContact(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override {}
  void read_restart_settings(FILE *) override {}
  void *extract(const char *, int &) override;

  // every atom type has its coefficients, or an error naming the first type without them (called
  // before LAMMPS's own init, whose message names no type)
  void check_coeffs() const;

  double contacts_local() const { return ncontact_local; }
  // a pair of types has rolling resistance (pair_coeff ... rolling)
  bool any_rolling() const
  {
    for (const auto &p : params)
      if (p.rolling) return true;
    return false;
  }
  double contact_elastic_energy() const { return e_el_local; }
  // for run style verlet/gpu
  const std::vector<demc::ContactParams> &contact_table() const { return params; }
  int freeze_bit() const { return freeze_group_bit; }
  class FixNeighHistory *history_fix() const { return fix_history; }
  void set_device_diagnostics(double ncontacts, double e_el)
  {
    ncontact_local = ncontacts;
    e_el_local = e_el;
  }

 protected:
  std::vector<demc::ContactParams> params;    // (ntypes+1)^2, symmetric
  int acc_index;
  int key_index;    // order keys (DEMC::atom_key_index)
  // coefficients of a restart file that pair_coeff would refuse, until pair_coeff replaces them
  std::map<std::pair<int, int>, std::string> restart_problems;
  void remap_partners();
  class FixDEMTimestep *fix_dt;
  double ncontact_local, e_el_local;

  int ntp1;               // ntypes + 1
  int restart_history;    // history values per contact of the restart file read (0: none)
  demc::ContactParams &param(int i, int j) { return params[i * ntp1 + j]; }
};

}    // namespace LAMMPS_NS

#endif
#endif
