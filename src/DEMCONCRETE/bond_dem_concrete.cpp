/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   Cohesive concrete link: the law itself is demc::concrete_link_step (lib/demc/include),
   shared with the CUDA kernels; BondDEMLinkBase binds it to LAMMPS's bond list and history.
------------------------------------------------------------------------- */

#include "bond_dem_concrete.h"

#include "dem_link_laws.h"

#include "comm.h"
#include "demc/macro_micro.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace DEMC;


BondDEMConcrete::BondDEMConcrete(LAMMPS *_lmp) :
    BondDEMLinkTyped<demc::ConcreteParams>(_lmp, demc::LINK_STATE_SIZE, "HISTORY_DEM_CONCRETE")
{
  single_extra = 7;
  svector = new double[single_extra];
}

BondDEMConcrete::~BondDEMConcrete()
{
  delete[] svector;
}

// links can stretch to the rupture opening (remnants: to the open factor) before they go
double BondDEMConcrete::max_link_stretch(const demc::ConcreteParams &p)
{
  // rupture opening at DIF d (linear): (1 + zeta_d) d T/E_mu = (1 + zeta) d^(m-1) T/E_mu,
  // largest at dif_max for m > 1, at d = 1 for m <= 1; bilinear: the same times the ratio of
  // its rupture opening to the linear one's, which grows with zeta_d and so is largest at d = 1
  double dif_factor = 1.0;
  if (p.rate && p.rate_energy > 1.0) dif_factor = std::pow(p.dif_max, p.rate_energy - 1.0);
  const double shape = demc::rupture_opening(1.0, p.zeta, p.soft_psi, p.soft_rho) / (1.0 + p.zeta);
  double stretch = 1.0 + (1.0 + p.zeta) * p.T * dif_factor / p.E * shape;
  if (p.remnant == demc::REMNANT_ALL) stretch = std::fmax(stretch, p.remnant_open);
  return stretch;
}

void BondDEMConcrete::compute(int eflag, int vflag)
{
  compute_links<ConcreteLaw>(eflag, vflag, params.data());
}

void BondDEMConcrete::init_history(int, double *h, double D0, double S)
{
  demc::LinkState s;
  demc::link_init(s, D0, S);
  std::memcpy(h, &s, sizeof(s));
}

bool BondDEMConcrete::history_intact(int, const double *h) const
{
  return ConcreteLaw::intact(*reinterpret_cast<const demc::LinkState *>(h));
}

/* ----------------------------------------------------------------------
   bond_coeff N micro E_mu rs T C0 phi_i phi_c zeta [keywords]
   bond_coeff N macro E nu T C0 phi_i phi_c zeta [hentz a b c] [keywords]
   keywords: softening linear|bilinear psi rho, remnant none|shear|all [open], coupling yes|no,
             rotation free|blocked|mtl [beta_r eta_r beta_tw eta_tw],
             rate fc tau dif_max (strain-rate dependence of T and of the fracture energy),
             rate_law malvar|mc2010, rate_energy m
------------------------------------------------------------------------- */

demc::ConcreteParams BondDEMConcrete::parse_coeff(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  if (narg < 9)
    error->all(FLERR,
               "Bond dem/concrete: got {} coefficients; expected bond_coeff N micro|macro E "
               "rs|nu T C0 phi_i phi_c zeta [keywords]",
               narg);

  demc::ConcreteParams p{};
  bool macro;
  if (strcmp(arg[1], "micro") == 0)
    macro = false;
  else if (strcmp(arg[1], "macro") == 0)
    macro = true;
  else
    error->all(FLERR, "Bond dem/concrete: expected micro or macro, got {}", arg[1]);

  double E = utils::numeric(FLERR, arg[2], false, lmp);
  double second = utils::numeric(FLERR, arg[3], false, lmp);
  p.T = utils::numeric(FLERR, arg[4], false, lmp);
  p.C0 = utils::numeric(FLERR, arg[5], false, lmp);
  p.tan_phi_i = tan_angle(FLERR, "Bond dem/concrete: phi_i", arg[6], lmp);
  p.tan_phi_c = tan_angle(FLERR, "Bond dem/concrete: phi_c", arg[7], lmp);
  p.zeta = utils::numeric(FLERR, arg[8], false, lmp);
  if (!(E > 0.0)) error->all(FLERR, "Bond dem/concrete: Young modulus must be > 0, got {}", arg[2]);
  if (!(p.T > 0.0)) error->all(FLERR, "Bond dem/concrete: T must be > 0, got {}", arg[4]);
  if (!(p.C0 >= 0.0)) error->all(FLERR, "Bond dem/concrete: C0 must be >= 0, got {}", arg[5]);
  if (!(p.zeta >= 0.0)) error->all(FLERR, "Bond dem/concrete: zeta must be >= 0, got {}", arg[8]);

  demc::HentzConstants h{2.5, 2.0, 2.65};
  p.remnant = demc::REMNANT_SHEAR;
  p.remnant_open = 1.0;
  p.coupling = 0;
  p.rotation = demc::ROT_FREE;

  // rate dependence: Malvar-Ross strength DIF, fracture-energy DIF = DIF^0.5 unless set
  double rate_fc = 0.0;
  bool rate_mc2010 = false;
  const char *rate_extra = nullptr;    // a rate_* keyword given (needs rate)
  p.rate_energy = demc::RATE_ENERGY_DEFAULT;

  int iarg = 9;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hentz") == 0) {
      if (!macro) error->all(FLERR, "Bond dem/concrete: hentz a b c applies to macro only");
      if (iarg + 4 > narg) error->all(FLERR, "Bond dem/concrete: hentz needs a b c");
      h.a = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      h.b = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      h.c = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(h.a > 0.0 && h.b > 0.0 && h.c > 0.0))
        error->all(FLERR, "Bond dem/concrete: hentz constants must be > 0, got {} {} {}",
                   arg[iarg + 1], arg[iarg + 2], arg[iarg + 3]);
      iarg += 4;
    } else if (strcmp(arg[iarg], "softening") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Bond dem/concrete: softening needs linear or bilinear psi rho");
      if (strcmp(arg[iarg + 1], "linear") == 0) {
        p.soft_psi = 0.0;
        p.soft_rho = 1.0;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "bilinear") == 0) {
        if (iarg + 4 > narg)
          error->all(FLERR, "Bond dem/concrete: softening bilinear needs psi rho (the kink's force "
                     "over the strength, the rupture opening over the kink's; fib MC2010: 0.2 5)");
        p.soft_psi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        p.soft_rho = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (!(p.soft_rho > 1.0))
          error->all(FLERR, "Bond dem/concrete: softening bilinear rho must be > 1, got {}",
                     arg[iarg + 3]);
        // a tail steeper than the first branch would not be a bilinear softening
        if (!(p.soft_psi > 0.0 && p.soft_psi <= (p.soft_rho - 1.0) / p.soft_rho))
          error->all(FLERR, "Bond dem/concrete: softening bilinear psi {} not in (0, {:.6g}] = "
                     "(0, (rho - 1)/rho] for rho {}", arg[iarg + 2], (p.soft_rho - 1.0) / p.soft_rho,
                     arg[iarg + 3]);
        iarg += 4;
      } else {
        error->all(FLERR, "Bond dem/concrete: softening must be linear or bilinear, got {}",
                   arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "remnant") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond dem/concrete: remnant needs none, shear or all");
      if (strcmp(arg[iarg + 1], "none") == 0) {
        p.remnant = demc::REMNANT_NONE;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "shear") == 0) {
        p.remnant = demc::REMNANT_SHEAR;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "all") == 0) {
        p.remnant = demc::REMNANT_ALL;
        if (iarg + 3 > narg) error->all(FLERR, "Bond dem/concrete: remnant all needs an open factor");
        p.remnant_open = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(p.remnant_open > 1.0 && p.remnant_open < 2.0))
          error->all(FLERR, "Bond dem/concrete: remnant all open factor must be in (1, 2), got {}",
                     arg[iarg + 2]);
        iarg += 3;
      } else {
        error->all(FLERR, "Bond dem/concrete: remnant must be none, shear or all, got {}",
                   arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "coupling") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond dem/concrete: coupling needs yes or no");
      p.coupling = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "rotation") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond dem/concrete: rotation needs free, blocked or mtl");
      if (strcmp(arg[iarg + 1], "free") == 0) {
        p.rotation = demc::ROT_FREE;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "blocked") == 0) {
        p.rotation = demc::ROT_BLOCKED;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "mtl") == 0) {
        if (iarg + 6 > narg)
          error->all(FLERR, "Bond dem/concrete: rotation mtl needs beta_r eta_r beta_tw eta_tw");
        p.rotation = demc::ROT_MTL;
        p.beta_r = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        p.eta_r = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        p.beta_tw = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
        p.eta_tw = utils::numeric(FLERR, arg[iarg + 5], false, lmp);
        for (int k = 2; k <= 5; k++)
          if (!(utils::numeric(FLERR, arg[iarg + k], false, lmp) >= 0.0))
            error->all(FLERR, "Bond dem/concrete: rotation mtl coefficients must be >= 0, got {}",
                       arg[iarg + k]);
        iarg += 6;
      } else {
        error->all(FLERR, "Bond dem/concrete: rotation must be free, blocked or mtl, got {}",
                   arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "rate") == 0) {
      if (iarg + 4 > narg)
        error->all(FLERR, "Bond dem/concrete: rate needs fc tau dif_max (compressive strength "
                   "[Pa], filter time [s], largest DIF)");
      const double fc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      p.rate_tau = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      p.dif_max = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(fc > 0.0)) error->all(FLERR, "Bond dem/concrete: rate fc must be > 0, got {}", arg[iarg + 1]);
      if (!(p.rate_tau > 0.0))
        error->all(FLERR, "Bond dem/concrete: rate tau must be > 0, got {}", arg[iarg + 2]);
      if (!(p.dif_max >= 1.0))
        error->all(FLERR, "Bond dem/concrete: rate dif_max must be >= 1, got {}", arg[iarg + 3]);
      p.rate = 1;
      rate_fc = fc;
      iarg += 4;
    } else if (strcmp(arg[iarg], "rate_law") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond dem/concrete: rate_law needs malvar or mc2010");
      if (strcmp(arg[iarg + 1], "malvar") == 0)
        rate_mc2010 = false;
      else if (strcmp(arg[iarg + 1], "mc2010") == 0)
        rate_mc2010 = true;
      else
        error->all(FLERR, "Bond dem/concrete: rate_law must be malvar or mc2010, got {}",
                   arg[iarg + 1]);
      rate_extra = arg[iarg];
      iarg += 2;
    } else if (strcmp(arg[iarg], "rate_energy") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Bond dem/concrete: rate_energy needs the exponent m of DIF_G = DIF^m");
      p.rate_energy = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(p.rate_energy >= 0.0 && p.rate_energy <= 2.0))
        error->all(FLERR,
                   "Bond dem/concrete: rate_energy m must be in [0, 2] (0: static fracture "
                   "energy, 2: fixed zeta), got {}",
                   arg[iarg + 1]);
      rate_extra = arg[iarg];
      iarg += 2;
    } else {
      DEMC::unknown_keyword(lmp, "Bond dem/concrete", arg[iarg],
                            "hentz, softening, remnant, rotation, coupling, rate");
    }
  }

  if (rate_extra && !p.rate)
    error->all(FLERR, "Bond dem/concrete: {} needs the rate keyword (rate fc tau dif_max)",
               rate_extra);
  if (p.rate) {
    if (rate_mc2010) {
      // fib Model Code 2010, 5.1.11.2 (tensile strength under impact)
      p.rate_delta = 0.018;
      p.rate_beta = 0.0062;
      p.rate_switch = 10.0;
    } else {
      // Malvar & Ross (1998), f_c0 = 10 MPa; the two branches meet at 1/s
      p.rate_delta = 1.0 / (1.0 + 8.0 * rate_fc / 10.0e6);
      p.rate_beta = std::pow(10.0, 6.0 * p.rate_delta - 2.0);
      p.rate_switch = 1.0;
    }
    // the dynamic link must still soften: zeta_d >= 0 up to dif_max
    const double m = p.rate_energy;
    if (m < 2.0) {
      const double dif_lim = std::pow(1.0 + p.zeta, 1.0 / (2.0 - m));
      if (p.dif_max > dif_lim * (1.0 + 1e-12))
        error->all(FLERR,
                   "Bond dem/concrete: rate dif_max {} is above (1 + zeta)^(1/(2 - m)) = {:.6g} "
                   "(zeta {}, rate_energy m {}), where the link's elastic energy at its dynamic "
                   "strength already exceeds DIF_G times its fracture energy: lower dif_max or "
                   "raise rate_energy",
                   p.dif_max, dif_lim, p.zeta, m);
    }
  }

  if (macro) {
    const double nu = second;
    if (!demc::hentz_nu_admissible(h, nu))
      error->all(FLERR,
                 "Bond dem/concrete: nu = {} is outside the admissible range (-1, 1/a = {:.6g}) "
                 "of the Hentz constants a = {}, b = {}, c = {}",
                 arg[3], 1.0 / h.a, h.a, h.b, h.c);
    p.rs = demc::hentz_rs(h, nu);
    p.E = demc::hentz_Emicro(h, E, nu);
  } else {
    if (!(second >= 0.0)) error->all(FLERR, "Bond dem/concrete: rs = Ks/Kn must be >= 0, got {}", arg[3]);
    p.rs = second;
    p.E = E;
  }
  return p;
}

void BondDEMConcrete::coeff(int narg, char **arg)
{
  const demc::ConcreteParams p = parse_coeff(lmp, narg, arg);
  set_coeffs(arg, p, max_link_stretch(p));
}

/* ----------------------------------------------------------------------
   compute bond/local: b1 D0, b2 S, b3 opening D-D0, b4 damage, b5 state (0 intact,
   1 softening, 2 remnant), b6 normal force (compression > 0), b7 |shear force|
------------------------------------------------------------------------- */

double BondDEMConcrete::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  return single_link<ConcreteLaw>(type, i, j, fforce, params[type > 0 ? type : 0]);
}

