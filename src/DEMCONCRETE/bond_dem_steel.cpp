/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   Steel rebar link: the law is demc::steel_link_step (lib/gpu_dem/include), shared with the
   CUDA kernels; BondDEMLink binds it to LAMMPS's bond list and history.
------------------------------------------------------------------------- */

#include "bond_dem_steel.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace DEMC;

namespace {
struct SteelLaw {
  using Params = demc::SteelParams;
  using State = demc::SteelState;
  static demc::SteelResult step(const Params &p, const demc::PairKin &k, State &s, double dt, int,
                                int)
  {
    return demc::steel_link_step(p, k, s, dt);
  }
  // a bar link that has yielded counts as "softening" (no longer elastic)
  static int state_class(const Params &, const State &s)
  {
    return s.eps_p != 0.0 ? CNT_SOFTENING : CNT_INTACT;
  }
  static void tally(double **acc, int i1, int i2, int nlocal, const demc::SteelResult &r)
  {
    tally_pair(acc, ACC_WPLAST, i1, i2, nlocal, r.w_plast);
    tally_pair(acc, ACC_WFRAC, i1, i2, nlocal, r.w_frac);
  }
};
static_assert(sizeof(demc::SteelState) == demc::STEEL_STATE_SIZE * sizeof(double),
              "SteelState must be the bond history layout");
}    // namespace

BondDEMSteel::BondDEMSteel(LAMMPS *_lmp) :
    BondDEMLinkTyped<demc::SteelParams>(_lmp, demc::STEEL_STATE_SIZE, "HISTORY_DEM_STEEL")
{
  single_extra = 7;
  svector = new double[single_extra];
}

BondDEMSteel::~BondDEMSteel()
{
  delete[] svector;
}

/* ----------------------------------------------------------------------
   bond_coeff N Es nu_s fy Eh eps_u phi [hardening isotropic|kinematic]
------------------------------------------------------------------------- */

demc::SteelParams BondDEMSteel::parse_coeff(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  Atom *atom = lmp->atom;
  (void) atom;
  if (narg < 7)
    error->all(FLERR,
               "Bond dem/steel: got {} coefficients; expected bond_coeff N Es nu_s fy Eh eps_u phi "
               "[hardening isotropic|kinematic]",
               narg);
  demc::SteelParams p{};
  p.Es = utils::numeric(FLERR, arg[1], false, lmp);
  const double nu = utils::numeric(FLERR, arg[2], false, lmp);
  p.fy = utils::numeric(FLERR, arg[3], false, lmp);
  p.Eh = utils::numeric(FLERR, arg[4], false, lmp);
  p.eps_u = utils::numeric(FLERR, arg[5], false, lmp);
  p.phi = utils::numeric(FLERR, arg[6], false, lmp);
  p.hardening = demc::HARD_ISOTROPIC;
  if (!(p.Es > 0.0)) error->all(FLERR, "Bond dem/steel: Es must be > 0, got {}", arg[1]);
  if (!(nu > -1.0 && nu < 0.5)) error->all(FLERR, "Bond dem/steel: nu_s must be in (-1, 0.5), got {}", arg[2]);
  if (!(p.fy > 0.0)) error->all(FLERR, "Bond dem/steel: yield stress fy must be > 0, got {}", arg[3]);
  if (!(p.Eh >= 0.0 && p.Eh < p.Es))
    error->all(FLERR, "Bond dem/steel: hardening modulus Eh must be in [0, Es), got {}", arg[4]);
  if (!(p.eps_u > p.fy / p.Es))
    error->all(FLERR, "Bond dem/steel: eps_u = {} is below the yield strain fy/Es = {:.6g}", arg[5],
               p.fy / p.Es);
  if (!(p.phi > 0.0)) error->all(FLERR, "Bond dem/steel: bar diameter phi must be > 0, got {}", arg[6]);
  p.Gs = p.Es / (2.0 * (1.0 + nu));
  int iarg = 7;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hardening") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond dem/steel: hardening needs isotropic or kinematic");
      if (strcmp(arg[iarg + 1], "isotropic") == 0)
        p.hardening = demc::HARD_ISOTROPIC;
      else if (strcmp(arg[iarg + 1], "kinematic") == 0)
        p.hardening = demc::HARD_KINEMATIC;
      else
        error->all(FLERR, "Bond dem/steel: hardening must be isotropic or kinematic, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Bond dem/steel: unknown keyword {}", arg[iarg]);
    }
  }
  return p;
}

void BondDEMSteel::coeff(int narg, char **arg)
{
  const demc::SteelParams p = parse_coeff(lmp, narg, arg);
  set_coeffs(arg, p, max_link_stretch(p));
}

double BondDEMSteel::max_link_stretch(const demc::SteelParams &p)
{
  return 1.0 + p.eps_u;
}

void BondDEMSteel::compute(int eflag, int vflag)
{
  compute_links<SteelLaw>(eflag, vflag, params.data());
}

void BondDEMSteel::init_history(int, double *h, double D0, double /*S*/)
{
  demc::SteelState s;
  demc::steel_init(s, D0);
  std::memcpy(h, &s, sizeof(s));
}

bool BondDEMSteel::history_intact(int, const double *h) const
{
  return h[3] == demc::LINK_INTACT;
}

/* ----------------------------------------------------------------------
   compute bond/local: b1 L0, b2 axial strain, b3 axial stress (tension > 0), b4 plastic strain,
   b5 state (0 elastic, 1 yielded), b6 axial force (compression > 0), b7 |bending moment|
------------------------------------------------------------------------- */

double BondDEMSteel::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  demc::SteelState st;
  if (history_of(i, j, reinterpret_cast<double *>(&st)) < 0) return 0.0;
  demc::PairKin kin = gather_kin(atom->x, atom->v, atom->omega, atom->radius, i, j);
  domain->minimum_image(kin.d.x, kin.d.y, kin.d.z);
  const demc::SteelResult r = demc::steel_link_step(params[type], kin, st, 0.0);
  svector[0] = st.L0;
  svector[1] = r.strain;
  svector[2] = r.stress;
  svector[3] = st.eps_p;
  svector[4] = st.eps_p != 0.0 ? 1.0 : 0.0;
  svector[5] = r.Fn;
  svector[6] = demc::norm(st.Mb);
  fforce = r.Fn / (st.L0 * (1.0 + r.strain));
  return r.e_el;
}

