/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   Cohesive concrete link: the law itself is demc::concrete_link_step (lib/gpu_dem/include),
   shared with the CUDA kernels; this file binds it to LAMMPS's bond list and history.
------------------------------------------------------------------------- */

#include "bond_dem_concrete.h"

#include "atom.h"
#include "comm.h"
#include "dem_common.h"
#include "demc/contact.h"
#include "demc/macro_micro.h"
#include "domain.h"
#include "error.h"
#include "fix_bond_history.h"
#include "fix_dem_timestep.h"
#include "fix_store_local.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace DEMC;

static constexpr double EPSILON = 1e-30;
// columns of the breaks/local records
enum { BRK_ID1 = 0, BRK_ID2, BRK_TIME, BRK_MODE, BRK_X, BRK_Y, BRK_Z, BRK_N };

static inline void load_state(const double *h, demc::LinkState &s)
{
  s.D0 = h[0];
  s.S = h[1];
  s.dmax = h[2];
  s.status = h[3];
  s.Fs = demc::vec3{h[4], h[5], h[6]};
  s.Mr = demc::vec3{h[7], h[8], h[9]};
  s.Mt = h[10];
}

static inline void save_state(double *h, const demc::LinkState &s)
{
  h[0] = s.D0;
  h[1] = s.S;
  h[2] = s.dmax;
  h[3] = s.status;
  h[4] = s.Fs.x;
  h[5] = s.Fs.y;
  h[6] = s.Fs.z;
  h[7] = s.Mr.x;
  h[8] = s.Mr.y;
  h[9] = s.Mr.z;
  h[10] = s.Mt;
}

/* ---------------------------------------------------------------------- */

BondDEMConcrete::BondDEMConcrete(LAMMPS *_lmp) :
    BondBPM(_lmp), surface(demc::SURFACE_MIN), acc_index(-1), fix_dt(nullptr),
    fix_breaks(nullptr), id_fix_breaks(nullptr), breaks_freq(0), e_el_local(0.0),
    synced_step(-1)
{
  partial_flag = 1;
  writedata = 0;
  nhistory = demc::LINK_STATE_SIZE;
  update_flag = 1;
  id_fix_bond_history = utils::strdup("HISTORY_DEM_CONCRETE");
  single_extra = 7;
  svector = new double[single_extra];
  for (double &c : counts_local) c = 0.0;
}

BondDEMConcrete::~BondDEMConcrete()
{
  delete[] svector;
  if (id_fix_breaks) modify->delete_fix(id_fix_breaks);
  delete[] id_fix_breaks;
  if (allocated) memory->destroy(setflag);
}

void BondDEMConcrete::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  params.assign(np1, demc::ConcreteParams{});
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_style dem/concrete [surface min|mean] [breaks/local ID N] + BondBPM keywords
------------------------------------------------------------------------- */

void BondDEMConcrete::settings(int narg, char **arg)
{
  BondBPM::settings(narg, arg);
  for (std::size_t k = 0; k < leftover_iarg.size(); k++) {
    int iarg = leftover_iarg[k];
    if (strcmp(arg[iarg], "surface") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "Bond dem/concrete: surface needs min or mean");
      if (strcmp(arg[iarg + 1], "min") == 0)
        surface = demc::SURFACE_MIN;
      else if (strcmp(arg[iarg + 1], "mean") == 0)
        surface = demc::SURFACE_MEAN;
      else
        error->all(FLERR, "Bond dem/concrete: surface must be min or mean, got {}", arg[iarg + 1]);
      k += 1;
    } else if (strcmp(arg[iarg], "breaks/local") == 0) {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Bond dem/concrete: breaks/local needs a fix ID and a frequency");
      delete[] id_fix_breaks;
      id_fix_breaks = utils::strdup(arg[iarg + 1]);
      breaks_freq = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (breaks_freq <= 0)
        error->all(FLERR, "Bond dem/concrete: breaks/local frequency must be > 0, got {}",
                   arg[iarg + 2]);
      if (!modify->get_fix_by_id(id_fix_breaks))
        modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", id_fix_breaks, breaks_freq, (int) BRK_N));
      k += 2;
    } else {
      error->all(FLERR, "Bond dem/concrete: unknown keyword {}", arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   bond_coeff N micro E_mu rs T C0 phi_i phi_c zeta [keywords]
   bond_coeff N macro E nu T C0 phi_i phi_c zeta [hentz a b c] [keywords]
   keywords: remnant none|shear|all [open], coupling yes|no,
             rotation free|blocked|mtl [beta_r eta_r beta_tw eta_tw]
------------------------------------------------------------------------- */

void BondDEMConcrete::coeff(int narg, char **arg)
{
  if (narg < 9)
    error->all(FLERR,
               "Bond dem/concrete: got {} coefficients; expected bond_coeff N micro|macro E "
               "rs|nu T C0 phi_i phi_c zeta [keywords]",
               narg);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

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
    } else {
      error->all(FLERR, "Bond dem/concrete: unknown keyword {}", arg[iarg]);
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

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    params[i] = p;
    setflag[i] = 1;
    count++;
    // links can stretch to the rupture opening (remnants: to the open factor) before they go
    double stretch = 1.0 + (1.0 + p.zeta) * p.T / p.E;
    if (p.remnant == demc::REMNANT_ALL) stretch = std::fmax(stretch, p.remnant_open);
    max_stretch = std::fmax(max_stretch, stretch);
  }
  if (count == 0) error->all(FLERR, "Bond dem/concrete: no bond type in range {}", arg[0]);
}

/* ---------------------------------------------------------------------- */

void BondDEMConcrete::init_style()
{
  BondBPM::init_style();
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Bond dem/concrete requires atom style bpm/sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Bond dem/concrete requires ghost velocities: use comm_modify vel yes");
  if (domain->dimension == 2) error->all(FLERR, "Bond dem/concrete is three-dimensional only");

  acc_index = atom_acc_index(lmp);
  fix_dt = nullptr;
  auto dtfix = modify->get_fix_by_style("^dem/timestep$");
  if (!dtfix.empty()) fix_dt = dynamic_cast<FixDEMTimestep *>(dtfix[0]);
  fix_breaks = nullptr;
  if (id_fix_breaks) {
    fix_breaks = dynamic_cast<FixStoreLocal *>(modify->get_fix_by_id(id_fix_breaks));
    if (!fix_breaks)
      error->all(FLERR, "Bond dem/concrete: breaks/local fix {} is missing", id_fix_breaks);
    fix_breaks->nvalues = BRK_N;
  }
}

/* ----------------------------------------------------------------------
   reference state of links made by other commands (create_bonds, data files, fix bond/create):
   D0 from the current distance, S from the surface setting
------------------------------------------------------------------------- */

void BondDEMConcrete::store_bond(int n, int i, int j)
{
  double **x = atom->x;
  double *radius = atom->radius;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
  const double D0 = sqrt(dx * dx + dy * dy + dz * dz);
  const double S = demc::interaction_surface(radius[i], radius[j], surface);
  demc::LinkState s;
  demc::link_init(s, D0, S);
  save_state(fix_bond_history->bondstore[n], s);

  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (int a = 0; a < 2; a++) {
    int me = a ? j : i, other = a ? i : j;
    if (me >= nlocal) continue;
    for (int m = 0; m < atom->num_bond[me]; m++)
      if (atom->bond_atom[me][m] == tag[other])
        for (int k = 0; k < nhistory; k++)
          fix_bond_history->update_atom_value(me, m, k, fix_bond_history->bondstore[n][k]);
  }
}

void BondDEMConcrete::store_data()
{
  // links created by create_links already carry D0 and S; the others get them now
  double **x = atom->x;
  double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      if (fix_bond_history->get_atom_value(i, m, 0) > EPSILON) continue;
      int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0) error->one(FLERR, "Bond dem/concrete: atom {} of a link is missing", atom->bond_atom[i][m]);
      j = domain->closest_image(i, j);
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      demc::LinkState s;
      demc::link_init(s, sqrt(dx * dx + dy * dy + dz * dz),
                      demc::interaction_surface(radius[i], radius[j], surface));
      double h[demc::LINK_STATE_SIZE];
      save_state(h, s);
      for (int k = 0; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, h[k]);
    }
  }
  fix_bond_history->post_neighbor();
}

void BondDEMConcrete::set_link_reference(int i, int m, double D0, double S)
{
  demc::LinkState s;
  demc::link_init(s, D0, S);
  double h[demc::LINK_STATE_SIZE];
  save_state(h, s);
  for (int k = 0; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, h[k]);
}

/* ----------------------------------------------------------------------
   a link must be seen by both owners: its length (with the stretch it may reach) must fit in
   the ghost cutoff
------------------------------------------------------------------------- */

void BondDEMConcrete::check_ghost_cutoff()
{
  if (comm->nprocs == 1 && !domain->xperiodic && !domain->yperiodic && !domain->zperiodic) return;
  double lmax = 0.0;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++)
    if (neighbor->bondlist[n][2] > 0) lmax = std::fmax(lmax, bondstore[n][0]);
  double all;
  MPI_Allreduce(&lmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  const double need = all * max_stretch;
  const double have = comm->get_comm_cutoff();
  if (need > have)
    error->all(FLERR,
               "Bond dem/concrete: the longest link ({:.6g} m, {:.6g} m at its largest stretch) "
               "does not fit in the ghost cutoff {:.6g} m; use comm_modify cutoff {:.6g} or more",
               all, need, have, need * 1.05);
}

/* ---------------------------------------------------------------------- */

void BondDEMConcrete::compute(int eflag, int vflag)
{
  if (!fix_bond_history->stored_flag) {
    fix_bond_history->stored_flag = true;
    store_data();
  }
  if (hybrid_flag) fix_bond_history->compress_history();

  ev_init(eflag, vflag);

  // during setup the forces of the current state are rebuilt without advancing any history,
  // so a continued run (or a restart) takes exactly the steps an uninterrupted run takes
  const bool setup = update->setupflag;
  if (setup) check_ghost_cutoff();
  const double dt = setup ? 0.0 : update->dt;

  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  double **f = atom->f;
  double **torque = atom->torque;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  double **acc = atom_acc(lmp, acc_index);
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double **bondstore = fix_bond_history->bondstore;

  for (double &c : counts_local) c = 0.0;
  e_el_local = 0.0;

  for (int n = 0; n < nbondlist; n++) {
    if (bondlist[n][2] <= 0) continue;
    int i1 = bondlist[n][0], i2 = bondlist[n][1];
    const int type = bondlist[n][2];
    if (tag[i2] < tag[i1]) std::swap(i1, i2);    // identical arithmetic on both owners

    double *h = bondstore[n];
    if (h[0] < EPSILON || std::isnan(h[0])) store_bond(n, i1, i2);
    demc::LinkState st;
    load_state(h, st);
    const demc::ConcreteParams &p = params[type];
    const demc::PairKin kin = gather_kin(x, v, omega, radius, i1, i2);
    const demc::LinkResult r = demc::concrete_link_step(p, kin, st, dt);

    if (!setup) {
      save_state(h, st);
      tally_pair(acc, ACC_WFRAC, i1, i2, nlocal, r.w_frac);
      tally_pair(acc, ACC_WFRIC, i1, i2, nlocal, r.w_fric);
      if (r.event != demc::EV_NONE) {
        const int col = r.event == demc::EV_BREAK_TENSION ? ACC_NBREAK_T
            : r.event == demc::EV_BREAK_SHEAR             ? ACC_NBREAK_S
                                                          : ACC_NSEP;
        tally_pair(acc, col, i1, i2, nlocal, 1.0);
        // record once: by the owner of the lower-ID DE
        if (fix_breaks && i1 < nlocal) {
          double rec[BRK_N] = {(double) tag[i1],
                               (double) tag[i2],
                               update->atime + (update->ntimestep - update->atimestep) * update->dt,
                               (double) r.event,
                               x[i1][0] + r.li * r.n.x,
                               x[i1][1] + r.li * r.n.y,
                               x[i1][2] + r.li * r.n.z};
          fix_breaks->add_data(rec, i1, i2);
        }
      }
      if (r.removed) {
        bondlist[n][2] = 0;
        process_broken(i1, i2);
        continue;
      }
    } else if (r.removed) {
      continue;
    }

    if (newton_bond || i1 < nlocal) {
      add3(f[i1], -r.F);
      add3(torque[i1], r.Ti);
      if (fix_dt) fix_dt->add(i1, r.n, r.Kn, r.Ks, r.li, r.Kr, r.Ktw);
    }
    if (newton_bond || i2 < nlocal) {
      add3(f[i2], r.F);
      add3(torque[i2], r.Tj);
      if (fix_dt) fix_dt->add(i2, r.n, r.Kn, r.Ks, r.lj, r.Kr, r.Ktw);
    }

    const double w = (i1 < nlocal ? 0.5 : 0.0) + (i2 < nlocal ? 0.5 : 0.0);
    if (st.status == demc::LINK_REMNANT)
      counts_local[CNT_REMNANT] += w;
    else if (st.dmax > p.T / p.E * st.D0)
      counts_local[CNT_SOFTENING] += w;
    else
      counts_local[CNT_INTACT] += w;
    e_el_local += w * r.e_el;

    if (evflag)
      ev_tally_xyz(i1, i2, nlocal, newton_bond, r.e_el, -r.F.x, -r.F.y, -r.F.z, -kin.d.x,
                   -kin.d.y, -kin.d.z);
  }

  if (hybrid_flag) fix_bond_history->uncompress_history();
}

/* ---------------------------------------------------------------------- */

void BondDEMConcrete::link_counts(double *cnt) const
{
  for (int k = 0; k < CNT_N; k++) cnt[k] += counts_local[k];
}

void BondDEMConcrete::intact_links_per_atom(double *cnt)
{
  const int nlocal = atom->nlocal;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0 || !setflag[type]) continue;
    if (bondstore[n][3] != demc::LINK_INTACT) continue;
    if (bondlist[n][0] < nlocal) cnt[bondlist[n][0]] += 1.0;
    if (bondlist[n][1] < nlocal) cnt[bondlist[n][1]] += 1.0;
  }
}

/* ----------------------------------------------------------------------
   the per-atom history copies are refreshed only before atoms migrate; single() (compute
   bond/local) needs the current state, so copy it once per step when asked
------------------------------------------------------------------------- */

void BondDEMConcrete::sync_history_to_atoms()
{
  if (synced_step == update->ntimestep || !fix_bond_history->stored_flag) return;
  synced_step = update->ntimestep;
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0 || !setflag[type]) continue;
    for (int a = 0; a < 2; a++) {
      const int me = bondlist[n][a], other = bondlist[n][1 - a];
      if (me >= nlocal) continue;
      for (int m = 0; m < atom->num_bond[me]; m++)
        if (atom->bond_atom[me][m] == tag[other])
          for (int k = 0; k < nhistory; k++)
            fix_bond_history->update_atom_value(me, m, k, bondstore[n][k]);
    }
  }
}

/* ----------------------------------------------------------------------
   compute bond/local: b1 D0, b2 S, b3 opening D-D0, b4 damage, b5 state (0 intact,
   1 softening, 2 remnant), b6 normal force (compression > 0), b7 |shear force|
------------------------------------------------------------------------- */

double BondDEMConcrete::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  sync_history_to_atoms();
  tagint *tag = atom->tag;
  if (tag[j] < tag[i]) std::swap(i, j);
  int owner = i, other = j;
  if (owner >= atom->nlocal) std::swap(owner, other);
  int slot = -1;
  for (int m = 0; m < atom->num_bond[owner]; m++)
    if (atom->bond_atom[owner][m] == tag[other]) slot = m;
  if (slot < 0) return 0.0;
  double h[demc::LINK_STATE_SIZE];
  for (int k = 0; k < nhistory; k++) h[k] = fix_bond_history->get_atom_value(owner, slot, k);
  demc::LinkState st;
  load_state(h, st);
  if (st.D0 < EPSILON) return 0.0;
  const demc::ConcreteParams &p = params[type];
  demc::PairKin kin = gather_kin(atom->x, atom->v, atom->omega, atom->radius, i, j);
  // compute bond/local may hand over any image of the partner
  domain->minimum_image(kin.d.x, kin.d.y, kin.d.z);
  const demc::LinkResult r = demc::concrete_link_step(p, kin, st, 0.0);
  svector[0] = st.D0;
  svector[1] = st.S;
  svector[2] = r.delta;
  svector[3] = r.damage;
  svector[4] = st.status == demc::LINK_REMNANT ? 2.0 : (st.dmax > p.T / p.E * st.D0 ? 1.0 : 0.0);
  svector[5] = r.Fn;
  svector[6] = demc::norm(st.Fs);
  // LAMMPS convention: force on i = (x_i - x_j) * fforce
  fforce = r.Fn / (r.delta + st.D0);
  return r.e_el;
}

/* ---------------------------------------------------------------------- */

void BondDEMConcrete::write_params(FILE *fp)
{
  fwrite(&surface, sizeof(int), 1, fp);
  fwrite(&params[1], sizeof(demc::ConcreteParams), atom->nbondtypes, fp);
  fwrite(&setflag[1], sizeof(int), atom->nbondtypes, fp);
}

void BondDEMConcrete::read_params(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &surface, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &params[1], sizeof(demc::ConcreteParams), atom->nbondtypes, fp, nullptr,
                  error);
    utils::sfread(FLERR, &setflag[1], sizeof(int), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&surface, 1, MPI_INT, 0, world);
  MPI_Bcast(&params[1], sizeof(demc::ConcreteParams) * atom->nbondtypes, MPI_BYTE, 0, world);
  MPI_Bcast(&setflag[1], atom->nbondtypes, MPI_INT, 0, world);
}

void BondDEMConcrete::write_restart(FILE *fp)
{
  BondBPM::write_restart(fp);
  fwrite(&max_stretch, sizeof(double), 1, fp);
  write_params(fp);
  // the breaks/local record keeps going after a restart
  int n = id_fix_breaks ? (int) strlen(id_fix_breaks) + 1 : 0;
  fwrite(&n, sizeof(int), 1, fp);
  if (n) {
    fwrite(id_fix_breaks, sizeof(char), n, fp);
    fwrite(&breaks_freq, sizeof(int), 1, fp);
  }
}

void BondDEMConcrete::read_restart(FILE *fp)
{
  BondBPM::read_restart(fp);
  allocate();
  if (comm->me == 0) utils::sfread(FLERR, &max_stretch, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&max_stretch, 1, MPI_DOUBLE, 0, world);
  read_params(fp);
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n) {
    delete[] id_fix_breaks;
    id_fix_breaks = new char[n];
    if (comm->me == 0) {
      utils::sfread(FLERR, id_fix_breaks, sizeof(char), n, fp, nullptr, error);
      utils::sfread(FLERR, &breaks_freq, sizeof(int), 1, fp, nullptr, error);
    }
    MPI_Bcast(id_fix_breaks, n, MPI_CHAR, 0, world);
    MPI_Bcast(&breaks_freq, 1, MPI_INT, 0, world);
    if (!modify->get_fix_by_id(id_fix_breaks))
      modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", id_fix_breaks, breaks_freq, (int) BRK_N));
  }
}

void *BondDEMConcrete::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "dem/link") == 0) return (void *) static_cast<DEMC::LinkStyle *>(this);
  return nullptr;
}
