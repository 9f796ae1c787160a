/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#include "dem_common.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

static const char ACC_NAME[] = "demc_acc";
static const char ACC_FIX[] = "DEMC_ATOM_ACC";

int DEMC::atom_acc_index(LAMMPS *lmp)
{
  int flag, cols;
  int index = lmp->atom->find_custom(ACC_NAME, flag, cols);
  if (index < 0) {
    // a restart file carries the values of a property/atom fix of this ID; defining it again
    // here restores them
    lmp->modify->add_fix(
        fmt::format("{} all property/atom d2_{} {} writedata no", ACC_FIX, ACC_NAME, (int) ACC_N));
    index = lmp->atom->find_custom(ACC_NAME, flag, cols);
    if (index < 0 || flag != 1 || cols != ACC_N)
      lmp->error->all(FLERR, "DEMCONCRETE: could not create per-DE accumulators {}", ACC_NAME);
  } else if (flag != 1 || cols != ACC_N) {
    lmp->error->all(FLERR, "DEMCONCRETE: per-atom property {} exists with the wrong shape", ACC_NAME);
  }
  return index;
}

double DEMC::tan_angle(const char *file, int line, const char *what, const char *str, LAMMPS *lmp)
{
  double deg = utils::numeric(file, line, str, false, lmp);
  if (!(deg >= 0.0 && deg < 90.0))
    lmp->error->all(file, line, "{} must be a friction angle in degrees in [0, 90), got {}", what,
                    str);
  return tan(deg * M_PI / 180.0);
}

/* ---------------------------------------------------------------------- */

#include "bond.h"
#include "bond_hybrid.h"
#include "dem_link_style.h"
#include "force.h"

static DEMC::LinkStyle *as_link_style(Bond *b)
{
  if (!b) return nullptr;
  int dim;
  return static_cast<DEMC::LinkStyle *>(b->extract("dem/link", dim));
}

DEMC::LinkStyle *DEMC::link_style_of_type(LAMMPS *lmp, int btype)
{
  Bond *b = lmp->force->bond;
  if (!b) return nullptr;
  if (auto hyb = dynamic_cast<BondHybrid *>(b)) {
    // the sub-style that received bond_coeff for this type
    for (int m = 0; m < hyb->nstyles; m++)
      if (hyb->styles[m]->setflag && hyb->styles[m]->setflag[btype])
        return as_link_style(hyb->styles[m]);
    return nullptr;
  }
  // a plain style: it must have coefficients for this type
  if (!b->setflag || !b->setflag[btype]) return nullptr;
  return as_link_style(b);
}

std::vector<DEMC::LinkStyle *> DEMC::link_styles(LAMMPS *lmp)
{
  std::vector<LinkStyle *> out;
  Bond *b = lmp->force->bond;
  if (auto hyb = dynamic_cast<BondHybrid *>(b)) {
    for (int m = 0; m < hyb->nstyles; m++)
      if (auto s = as_link_style(hyb->styles[m])) out.push_back(s);
  } else if (auto s = as_link_style(b)) {
    out.push_back(s);
  }
  return out;
}
