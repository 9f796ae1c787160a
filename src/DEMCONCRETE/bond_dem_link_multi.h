/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(dem/link,BondDEMLinkMulti);
// clang-format on
#else

#ifndef LMP_BOND_DEM_LINK_MULTI_H
#define LMP_BOND_DEM_LINK_MULTI_H

#include "bond_dem_interface.h"
#include "demc/any_link.h"
#include "demc/concrete_link.h"
#include "demc/steel_link.h"

#include <vector>

namespace LAMMPS_NS {

// One link style for reinforced concrete: each bond type selects its law (concrete, steel or
// interface) with the coefficients of the single-law style. Use it instead of bond_style
// hybrid: with several BPM styles whose history evolves, hybrid corrupts link histories at
// re-neighbouring in LAMMPS 4Feb2025 (doc/developer.md).
class BondDEMLinkMulti : public BondDEMInterface {
 public:
  enum Law {
    LAW_NONE = demc::LAW_NONE,
    LAW_CONCRETE = demc::LAW_CONCRETE,
    LAW_STEEL = demc::LAW_STEEL,
    LAW_INTERFACE = demc::LAW_INTERFACE
  };
  struct MultiParams {
    int law;
    demc::ConcreteParams concrete;
    demc::SteelParams steel;
    BondDEMInterface::Params iface;
  };

  BondDEMLinkMulti(class LAMMPS *);
  void compute(int, int) override;
  void coeff(int, char **) override;
  double single(int, double, int, int, double &) override;
  bool device_params(int type, demc::AnyLinkParams &out) const override;

 protected:
  std::vector<MultiParams> mparams;
  std::vector<demc::AnyLinkParams> aparams;    // the same, in the form the dispatch takes
  static demc::AnyLinkParams any_params(const MultiParams &);

  void allocate() override;
  void init_history(int type, double *h, double D0, double S) override;
  bool history_intact(int type, const double *h) const override;
  bool is_interface_type(int bt) const override { return mparams[bt].law == LAW_INTERFACE; }
  void write_params(FILE *) override;
  void read_params(FILE *) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
