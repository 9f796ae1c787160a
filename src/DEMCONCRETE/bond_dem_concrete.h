/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(dem/concrete,BondDEMConcrete);
// clang-format on
#else

#ifndef LMP_BOND_DEM_CONCRETE_H
#define LMP_BOND_DEM_CONCRETE_H

#include "bond_bpm.h"
#include "dem_link_style.h"
#include "demc/concrete_link.h"

#include <vector>

namespace LAMMPS_NS {

// Cohesive concrete link (physics.md sections 2-5): a BondBPM with evolving history.
class BondDEMConcrete : public BondBPM, public DEMC::LinkStyle {
 public:
  BondDEMConcrete(class LAMMPS *);
  ~BondDEMConcrete() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

  void link_counts(double *cnt) const override;
  double link_elastic_energy() const override { return e_el_local; }
  void intact_links_per_atom(double *cnt) override;

  // reference state written by create_links (history slot m of owned DE i)
  void set_link_reference(int i, int m, double D0, double S) override;
  int surface_mode() const override { return surface; }

 protected:
  std::vector<demc::ConcreteParams> params;
  int surface;                  // SurfaceMode for links without a stored reference
  int acc_index;                // per-DE accumulators
  class FixDEMTimestep *fix_dt;
  class FixStoreLocal *fix_breaks;
  char *id_fix_breaks;
  int breaks_freq;
  double counts_local[DEMC::CNT_N];
  double e_el_local;
  bigint synced_step;

  void allocate();
  void store_data();
  void store_bond(int n, int i, int j);
  void sync_history_to_atoms();
  void check_ghost_cutoff();
  void write_params(FILE *);
  void read_params(FILE *);
};

}    // namespace LAMMPS_NS

#endif
#endif
