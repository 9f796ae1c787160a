/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   bond_style dem/link: the concrete, steel and interface laws in one style, chosen per bond
   type; the history holds the largest law state (the interface link's 16 values).
------------------------------------------------------------------------- */

#include "bond_dem_link_multi.h"

#include "bond_dem_concrete.h"
#include "bond_dem_steel.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace DEMC;
using Multi = BondDEMLinkMulti;

namespace {
constexpr int NH = demc::INTERFACE_STATE_SIZE;
static_assert(demc::LINK_STATE_SIZE <= NH && demc::STEEL_STATE_SIZE <= NH,
              "the dem/link history must hold every law's state");

struct MultiState {
  double h[NH];
};
struct MultiResult {
  demc::vec3 F, Ti, Tj, n;
  double Kn, Ks, Kr, Ktw, li, lj, e_el, w_frac, w_fric, w_plast;
  int event, removed;
};

template <class R> void copy_common(MultiResult &m, const R &r)
{
  m.F = r.F;
  m.Ti = r.Ti;
  m.Tj = r.Tj;
  m.n = r.n;
  m.Kn = r.Kn;
  m.Ks = r.Ks;
  m.li = r.li;
  m.lj = r.lj;
  m.e_el = r.e_el;
  m.event = r.event;
  m.removed = r.removed;
}

// run law State of the first sizeof(State) doubles of the history
template <class State, class Step> auto with_state(MultiState &s, Step step)
{
  State st;
  std::memcpy(&st, s.h, sizeof(State));
  auto r = step(st);
  std::memcpy(s.h, &st, sizeof(State));
  return r;
}

struct MultiLaw {
  using Params = Multi::MultiParams;
  using State = MultiState;
  static MultiResult step(const Params &p, const demc::PairKin &k, State &s, double dt, int itype,
                          int jtype)
  {
    MultiResult m{};
    if (p.law == Multi::LAW_CONCRETE) {
      auto r = with_state<demc::LinkState>(s, [&](demc::LinkState &st) {
        return demc::concrete_link_step(p.concrete, k, st, dt);
      });
      copy_common(m, r);
      m.Kr = r.Kr;
      m.Ktw = r.Ktw;
      m.w_frac = r.w_frac;
      m.w_fric = r.w_fric;
    } else if (p.law == Multi::LAW_STEEL) {
      auto r = with_state<demc::SteelState>(
          s, [&](demc::SteelState &st) { return demc::steel_link_step(p.steel, k, st, dt); });
      copy_common(m, r);
      m.Kr = r.Kr;
      m.Ktw = r.Ktw;
      m.w_frac = r.w_frac;
      m.w_plast = r.w_plast;
    } else {
      const int steel_is_j = jtype == p.iface.steel_type && itype != p.iface.steel_type;
      auto r = with_state<demc::InterfaceState>(s, [&](demc::InterfaceState &st) {
        return demc::interface_link_step(p.iface.law, k, st, steel_is_j, dt);
      });
      copy_common(m, r);
      m.Kr = r.Kr_steel;
      m.w_frac = r.w_frac;
      m.w_fric = r.w_fric;
    }
    return m;
  }
  static int state_class(const Params &p, const State &s)
  {
    if (p.law == Multi::LAW_CONCRETE) {
      if (s.h[3] == demc::LINK_REMNANT) return CNT_REMNANT;
      return s.h[2] > p.concrete.T / p.concrete.E * s.h[0] ? CNT_SOFTENING : CNT_INTACT;
    }
    if (p.law == Multi::LAW_STEEL) return s.h[1] != 0.0 ? CNT_SOFTENING : CNT_INTACT;
    if (s.h[6] == demc::LINK_REMNANT) return CNT_REMNANT;
    return s.h[5] > p.iface.law.T / p.iface.law.E * s.h[0] ? CNT_SOFTENING : CNT_INTACT;
  }
  static void tally(double **acc, int i1, int i2, int nlocal, const MultiResult &r)
  {
    tally_pair(acc, ACC_WFRAC, i1, i2, nlocal, r.w_frac);
    tally_pair(acc, ACC_WFRIC, i1, i2, nlocal, r.w_fric);
    tally_pair(acc, ACC_WPLAST, i1, i2, nlocal, r.w_plast);
  }
};
}    // namespace

BondDEMLinkMulti::BondDEMLinkMulti(LAMMPS *_lmp) : BondDEMInterface(_lmp, "HISTORY_DEM_LINK") {}

void BondDEMLinkMulti::allocate()
{
  BondDEMInterface::allocate();
  mparams.assign(atom->nbondtypes + 1, MultiParams{});
}

/* ----------------------------------------------------------------------
   bond_coeff N concrete|steel|interface <coefficients of dem/concrete|steel|interface>
------------------------------------------------------------------------- */

void BondDEMLinkMulti::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Bond dem/link: bond_coeff N concrete|steel|interface <coefficients>");
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  MultiParams p{};
  double stretch;
  // the law's own parser sees "law coeff1 coeff2 ..." as "N coeff1 coeff2 ..."
  if (strcmp(arg[1], "concrete") == 0) {
    p.law = LAW_CONCRETE;
    p.concrete = BondDEMConcrete::parse_coeff(lmp, narg - 1, arg + 1);
    stretch = BondDEMConcrete::max_link_stretch(p.concrete);
  } else if (strcmp(arg[1], "steel") == 0) {
    p.law = LAW_STEEL;
    p.steel = BondDEMSteel::parse_coeff(lmp, narg - 1, arg + 1);
    stretch = BondDEMSteel::max_link_stretch(p.steel);
  } else if (strcmp(arg[1], "interface") == 0) {
    p.law = LAW_INTERFACE;
    p.iface = BondDEMInterface::parse_coeff(lmp, narg - 1, arg + 1);
    stretch = BondDEMInterface::max_link_stretch(p.iface);
  } else {
    error->all(FLERR, "Bond dem/link: law must be concrete, steel or interface, got {}", arg[1]);
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    mparams[i] = p;
    params[i] = p.iface;    // the interface machinery (links_created) reads these
    setflag[i] = 1;
    count++;
    max_stretch = std::fmax(max_stretch, stretch);
  }
  if (count == 0) error->all(FLERR, "Bond dem/link: no bond type in range {}", arg[0]);
}

void BondDEMLinkMulti::compute(int eflag, int vflag)
{
  compute_links<MultiLaw>(eflag, vflag, mparams.data());
  if (update->setupflag) check_interface_references();
}

void BondDEMLinkMulti::init_history(int type, double *h, double D0, double S)
{
  for (int k = 0; k < nhistory; k++) h[k] = 0.0;
  const int law = type > 0 ? mparams[type].law : LAW_NONE;
  if (law == LAW_CONCRETE) {
    demc::LinkState s;
    demc::link_init(s, D0, S);
    std::memcpy(h, &s, sizeof(s));
  } else if (law == LAW_STEEL) {
    demc::SteelState s;
    demc::steel_init(s, D0);
    std::memcpy(h, &s, sizeof(s));
  } else {
    BondDEMInterface::init_history(type, h, D0, S);
  }
}

bool BondDEMLinkMulti::history_intact(int type, const double *h) const
{
  const int law = mparams[type].law;
  if (law == LAW_INTERFACE) return h[6] == demc::LINK_INTACT;
  return h[3] == demc::LINK_INTACT;
}

/* ----------------------------------------------------------------------
   compute bond/local b1..b7: as the single-law style of the type's law
------------------------------------------------------------------------- */

double BondDEMLinkMulti::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  MultiState st;
  if (history_of(i, j, st.h) < 0) return 0.0;
  demc::PairKin kin = gather_kin(atom->x, atom->v, atom->omega, atom->radius, i, j);
  domain->minimum_image(kin.d.x, kin.d.y, kin.d.z);
  const MultiParams &p = mparams[type];
  const double D = demc::norm(kin.d);
  if (p.law == LAW_CONCRETE) {
    demc::LinkState s;
    std::memcpy(&s, st.h, sizeof(s));
    const auto r = demc::concrete_link_step(p.concrete, kin, s, 0.0);
    const double v[7] = {s.D0, s.S, r.delta, r.damage, (double) MultiLaw::state_class(p, st),
                         r.Fn, demc::norm(s.Fs)};
    std::memcpy(svector, v, sizeof(v));
    fforce = r.Fn / D;
    return r.e_el;
  }
  if (p.law == LAW_STEEL) {
    demc::SteelState s;
    std::memcpy(&s, st.h, sizeof(s));
    const auto r = demc::steel_link_step(p.steel, kin, s, 0.0);
    const double v[7] = {s.L0, r.strain, r.stress, s.eps_p, s.eps_p != 0.0 ? 1.0 : 0.0, r.Fn,
                         demc::norm(s.Mb)};
    std::memcpy(svector, v, sizeof(v));
    fforce = r.Fn / D;
    return r.e_el;
  }
  demc::InterfaceState s;
  std::memcpy(&s, st.h, sizeof(s));
  if (s.w == 0.0) return 0.0;
  const int steel_is_j = atom->type[j] == p.iface.steel_type && atom->type[i] != p.iface.steel_type;
  const auto r = demc::interface_link_step(p.iface.law, kin, s, steel_is_j, 0.0);
  const double v[7] = {s.D0, r.slip, r.tau, r.delta, (double) MultiLaw::state_class(p, st), r.Fn, r.Fb};
  std::memcpy(svector, v, sizeof(v));
  fforce = r.Fn / D;
  return r.e_el;
}

void BondDEMLinkMulti::write_params(FILE *fp)
{
  fwrite(&mparams[1], sizeof(MultiParams), atom->nbondtypes, fp);
  fwrite(&setflag[1], sizeof(int), atom->nbondtypes, fp);
}

void BondDEMLinkMulti::read_params(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &mparams[1], sizeof(MultiParams), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &setflag[1], sizeof(int), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&mparams[1], sizeof(MultiParams) * atom->nbondtypes, MPI_BYTE, 0, world);
  MPI_Bcast(&setflag[1], atom->nbondtypes, MPI_INT, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) params[i] = mparams[i].iface;
}
