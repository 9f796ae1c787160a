/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   The base of the DEMCONCRETE link styles (see bond_dem_link_base.h).
------------------------------------------------------------------------- */

#include "bond_dem_link_base.h"

#include "bond_hybrid.h"
#include "citeme.h"
#include "comm.h"
#include "dem_citation.h"
#include "demc/contact.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace DEMC;

// columns of the breaks/local records
enum { BRK_ID1 = 0, BRK_ID2, BRK_TIME, BRK_MODE, BRK_X, BRK_Y, BRK_Z, BRK_N };

BondDEMLinkBase::BondDEMLinkBase(LAMMPS *_lmp, int nhist, const char *history_id) :
    BondBPM(_lmp), surface(demc::SURFACE_MIN), acc_index(-1), key_index(-1), fix_dt(nullptr),
    fix_breaks(nullptr), id_fix_breaks(nullptr), breaks_freq(0), e_el_local(0.0),
    synced_step(-1)
{
  if (lmp->citeme) lmp->citeme->add(DEMC::cite_demconcrete);
  partial_flag = 1;
  writedata = 0;
  if (nhist > demc::ANY_LINK_HISTORY)
    error->all(FLERR, "DEMCONCRETE: link history of {} values exceeds {}", nhist, demc::ANY_LINK_HISTORY);
  nhistory = nhist;
  update_flag = 1;
  id_fix_bond_history = utils::strdup(history_id);
  for (double &c : counts_local) c = 0.0;
}

BondDEMLinkBase::~BondDEMLinkBase()
{
  if (id_fix_breaks && modify->get_fix_by_id(id_fix_breaks)) modify->delete_fix(id_fix_breaks);
  delete[] id_fix_breaks;
}

/* ----------------------------------------------------------------------
   bond_style dem/<law> [surface min|mean] [breaks/local ID N] + BondBPM keywords
------------------------------------------------------------------------- */

void BondDEMLinkBase::settings(int narg, char **arg)
{
  DEMC::require_si(lmp, fmt::format("Bond {}", force->bond_style).c_str());
  no_slots_error();
  BondBPM::settings(narg, arg);
  make_history_fix();
  for (std::size_t k = 0; k < leftover_iarg.size(); k++) {
    int iarg = leftover_iarg[k];
    if (strcmp(arg[iarg], "surface") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "Bond {}: surface needs min or mean", force->bond_style);
      if (strcmp(arg[iarg + 1], "min") == 0)
        surface = demc::SURFACE_MIN;
      else if (strcmp(arg[iarg + 1], "mean") == 0)
        surface = demc::SURFACE_MEAN;
      else
        error->all(FLERR, "Bond {}: surface must be min or mean, got {}", force->bond_style, arg[iarg + 1]);
      k += 1;
    } else if (strcmp(arg[iarg], "breaks/local") == 0) {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Bond {}: breaks/local needs a fix ID and a frequency", force->bond_style);
      delete[] id_fix_breaks;
      id_fix_breaks = utils::strdup(arg[iarg + 1]);
      breaks_freq = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (breaks_freq <= 0)
        error->all(FLERR, "Bond {}: breaks/local frequency must be > 0, got {}", force->bond_style,
                   arg[iarg + 2]);
      if (!modify->get_fix_by_id(id_fix_breaks))
        modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", id_fix_breaks, breaks_freq, (int) BRK_N));
      k += 2;
    } else {
      DEMC::unknown_keyword(lmp, fmt::format("Bond {}", force->bond_style).c_str(), arg[iarg],
                            "surface, breaks/local, and those of the BPM bond styles");
    }
  }
}

// the fix BOND_HISTORY of the link states, made at bond_style as LAMMPS 4Feb2025's
// BondBPM::settings makes it (4Jul2026 makes it only in BondBPM::init_style, at the first run):
// create_links writes the links' reference states into it before any run. A style read from a
// restart file gets it in BondBPM::init_style (with the states of the file), in both releases.
void BondDEMLinkBase::make_history_fix()
{
  if (fix_bond_history) return;
  auto *newfix = modify->replace_fix(
      id_fix_dummy_history,
      fmt::format("{} all BOND_HISTORY {} {}", id_fix_bond_history, update_flag, nhistory), 1);
  fix_bond_history = dynamic_cast<FixBondHistory *>(newfix);
  delete[] id_fix_dummy_history;
  id_fix_dummy_history = nullptr;
}

// BondBPM keeps the link states per atom and link slot; without slots LAMMPS says only
// "Cannot store bond variables without any bonds"
void BondDEMLinkBase::no_slots_error()
{
  if (atom->bond_per_atom == 0)
    error->all(FLERR,
               "Bond {}: the atoms have no link slots; give create_box (or read_data) "
               "extra/bond/per/atom N with N at least the number of links of a DE (e.g. 26)",
               force->bond_style);
}

void BondDEMLinkBase::init_style()
{
  no_slots_error();
  if (!restart_problems.empty()) {
    const auto &bad = *restart_problems.begin();
    error->all(FLERR,
               "Bond {}: the restart file gives bond type {} {}; the file is damaged: give the "
               "coefficients again with bond_coeff {} after read_restart",
               force->bond_style, bad.first, bad.second, bad.first);
  }
  BondBPM::init_style();
  // LAMMPS (4Feb2025, 4Jul2026): under bond_style hybrid, the evolving histories of several BPM
  // sub-styles are mixed up at re-neighbouring (FixBondHistory compress/uncompress); dem/link
  // holds every law in one style instead
  if (dynamic_cast<BondHybrid *>(force->bond) && n_histories > 1)
    error->all(FLERR,
               "Bond {}: use bond_style dem/link (one law per bond type) instead of bond_style "
               "hybrid with several link styles",
               force->bond_style);
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->rmass_flag)
    error->all(FLERR, "Bond {} requires atom style bpm/sphere (radius, rmass, omega, torque)",
               force->bond_style);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Bond {} requires ghost velocities: use comm_modify vel yes", force->bond_style);
  if (domain->dimension == 2) error->all(FLERR, "Bond {} is three-dimensional only", force->bond_style);
  DEMC::require_si(lmp, fmt::format("Bond {}", force->bond_style).c_str());
  DEMC::check_des(lmp, fmt::format("Bond {}", force->bond_style).c_str());

  acc_index = atom_acc_index(lmp);
  key_index = DEMC::atom_key_index(lmp);
  if (modify->get_fix_by_style("^DEM_LINK_SYNC$").empty())
    modify->add_fix("DEMC_LINK_SYNC all DEM_LINK_SYNC");
  DEMC::assign_keys(lmp);
  fix_dt = nullptr;
  auto dtfix = modify->get_fix_by_style("^dem/timestep$");
  if (!dtfix.empty()) fix_dt = dynamic_cast<FixDEMTimestep *>(dtfix[0]);
  fix_breaks = nullptr;
  if (id_fix_breaks) {
    fix_breaks = dynamic_cast<FixStoreLocal *>(modify->get_fix_by_id(id_fix_breaks));
    if (!fix_breaks)
      error->all(FLERR, "Bond {}: breaks/local fix {} is missing", force->bond_style, id_fix_breaks);
    fix_breaks->nvalues = BRK_N;
  }
}

void BondDEMLinkBase::record_event(int event, int i1, int i2, double li, const demc::vec3 &n)
{
  double **x = atom->x;
  tagint *tag = atom->tag;
  double rec[BRK_N] = {(double) tag[i1],
                       (double) tag[i2],
                       update->atime + (update->ntimestep - update->atimestep) * update->dt,
                       (double) event,
                       x[i1][0] + li * n.x,
                       x[i1][1] + li * n.y,
                       x[i1][2] + li * n.z};
  fix_breaks->add_data(rec, i1, i2);
}

// a link event of bond-list entry n found by the device-resident step: the breaks/local
// record (made by the owner of the lower-ID DE, as compute_links does) and the deletion
void BondDEMLinkBase::device_event(int n, int i1, int i2, int event, double time, const double *pos,
                               int removed)
{
  const int nlocal = atom->nlocal;
  if (fix_breaks && i1 < nlocal) {
    double rec[BRK_N] = {(double) atom->tag[i1], (double) atom->tag[i2], time, (double) event,
                         pos[0], pos[1], pos[2]};
    fix_breaks->add_data(rec, i1, i2);
  }
  if (removed) {
    neighbor->bondlist[n][2] = 0;
    process_broken(i1, i2);    // 4Jul2026: counted in BondBPM::nbroken, see count_device_breaks
  }
}

void BondDEMLinkBase::count_device_breaks()
{
#if DEMC_LAMMPS_BPM_COMPUTE_FRAME
  // the ranks call device_event() at different steps (each drains its own events), all of them
  // here; no force evaluation of the links (begin_links resets nbroken) comes in between
  int all = 0;
  MPI_Allreduce(&nbroken, &all, 1, MPI_INT, MPI_SUM, world);
  atom->nbonds -= all;
  nbroken = 0;
#endif
}

/* ----------------------------------------------------------------------
   reference state of links made by other commands (create_bonds, data files, fix bond/create):
   D0 from the current distance, S from the surface setting
------------------------------------------------------------------------- */

void BondDEMLinkBase::store_bond(int n, int i, int j)
{
  double **x = atom->x;
  double *radius = atom->radius;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
  int type = 0;
  for (int m = 0; m < atom->num_bond[i < atom->nlocal ? i : j] && !type; m++) {
    const int me = i < atom->nlocal ? i : j, other = i < atom->nlocal ? j : i;
    if (atom->bond_atom[me][m] == atom->tag[other]) type = atom->bond_type[me][m];
  }
  init_history(type, fix_bond_history->bondstore[n], sqrt(dx * dx + dy * dy + dz * dz),
               demc::interaction_surface(radius[i], radius[j], surface));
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

void BondDEMLinkBase::store_data()
{
  // links created by create_links already carry their reference; the others get it now
  double **x = atom->x;
  double *radius = atom->radius;
  std::vector<double> h(nhistory);
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      if (fix_bond_history->get_atom_value(i, m, 0) > 1e-30) continue;
      int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0)
        error->one(FLERR, "Bond {}: atom {} of a link is missing", force->bond_style, atom->bond_atom[i][m]);
      j = domain->closest_image(i, j);
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      init_history(type, h.data(), sqrt(dx * dx + dy * dy + dz * dz),
                   demc::interaction_surface(radius[i], radius[j], surface));
      for (int k = 0; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, h[k]);
    }
  }
}

void BondDEMLinkBase::begin_links()
{
#if DEMC_LAMMPS_BPM_COMPUTE_FRAME
  pre_compute();    // store_data() once, then post_neighbor(); compression; nbroken = 0
#else
  if (!fix_bond_history->stored_flag) {
    fix_bond_history->stored_flag = true;
    store_data();
    fix_bond_history->post_neighbor();    // the bond list's rows from the atoms' history
  }
  if (hybrid_flag) fix_bond_history->compress_history();
#endif
}

void BondDEMLinkBase::end_links()
{
#if DEMC_LAMMPS_BPM_COMPUTE_FRAME
  post_compute();    // expansion; atom->nbonds less the links broken (all ranks)
#else
  if (hybrid_flag) fix_bond_history->uncompress_history();
#endif
}

void BondDEMLinkBase::set_link_reference(int i, int m, double D0, double S)
{
  std::vector<double> h(nhistory);
  init_history(atom->bond_type[i][m], h.data(), D0, S);
  for (int k = 0; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, h[k]);
}

/* ----------------------------------------------------------------------
   a link must be seen by both owners: its length (with the stretch it may reach) must fit in
   the ghost cutoff
------------------------------------------------------------------------- */

void BondDEMLinkBase::check_ghost_cutoff()
{
  if (comm->nprocs == 1 && !domain->xperiodic && !domain->yperiodic && !domain->zperiodic) return;
  double lmax = 0.0;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++)
    if (neighbor->bondlist[n][2] > 0 && setflag[neighbor->bondlist[n][2]])
      lmax = std::fmax(lmax, bondstore[n][0]);
  double all;
  MPI_Allreduce(&lmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  const double need = all * max_stretch;
  const double have = comm->get_comm_cutoff();
  if (need > have)
    error->all(FLERR,
               "Bond {}: the longest link ({:.6g} m, {:.6g} m at its largest stretch) "
               "does not fit in the ghost cutoff {:.6g} m; use comm_modify cutoff {:.6g} or more",
               force->bond_style, all, need, have, need * 1.05);
}

/* ----------------------------------------------------------------------
   a fixed step (no fix dem/timestep) above 2 T_c of the links is unstable whatever the motion:
   the largest eigenfrequency of the DE system is at least sqrt(K_ww/m) of every DE and DOF
   (Rayleigh quotient of a unit vector), and velocity Verlet needs omega dt < 2
------------------------------------------------------------------------- */

void BondDEMLinkBase::check_fixed_step()
{
  double tc2 = 1.0e300;
  tagint who = 0;
  const int nlocal = atom->nlocal;
  if (k6_fixed.size() >= 6 * (std::size_t) nlocal) {
    for (int i = 0; i < nlocal; i++) {
      const double m = atom->rmass[i], R = atom->radius[i];
      const double t = demc::critical_time_sq(m, 0.4 * m * R * R, &k6_fixed[6 * i], &k6_fixed[6 * i + 3]);
      if (t >= 0.0 && t < tc2) {
        tc2 = t;
        who = atom->tag[i];
      }
    }
  }
  std::fill(k6_fixed.begin(), k6_fixed.end(), 0.0);
  double all;
  MPI_Allreduce(&tc2, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (all >= 1.0e299) return;
  bigint mine = (tc2 == all) ? (bigint) who : 0, whoall;
  MPI_Allreduce(&mine, &whoall, 1, MPI_LMP_BIGINT, MPI_MAX, world);
  const double tc = sqrt(all);
  if (update->dt > 2.0 * tc)
    error->all(FLERR,
               "Bond {}: the time step {:.6g} s is more than twice the critical time T_c = "
               "{:.6g} s of the links (set by DE {}), where the integration is unstable; use fix "
               "dem/timestep (adaptive step) or timestep {:.3g} or less",
               force->bond_style, update->dt, tc, (tagint) whoall, 0.8 * tc);
}

void BondDEMLinkBase::check_states()
{
  int bad = -1;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist && bad < 0; n++) {
    if (neighbor->bondlist[n][2] <= 0 || !setflag[neighbor->bondlist[n][2]]) continue;
    for (int k = 0; k < nhistory; k++)
      if (!std::isfinite(bondstore[n][k])) bad = n;
  }
  tagint ids[2] = {0, 0};
  if (bad >= 0) {
    ids[0] = atom->tag[neighbor->bondlist[bad][0]];
    ids[1] = atom->tag[neighbor->bondlist[bad][1]];
  }
  tagint all[2];
  MPI_Allreduce(ids, all, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all[0])
    error->all(FLERR,
               "Bond {}: the link of DEs {} and {} has a non-finite state (damaged restart "
               "file?); it cannot be continued",
               force->bond_style, all[0], all[1]);
}

/* ---------------------------------------------------------------------- */

void BondDEMLinkBase::link_counts(double *cnt) const
{
  for (int k = 0; k < CNT_N; k++) cnt[k] += counts_local[k];
}

void BondDEMLinkBase::intact_links_per_atom(double *cnt)
{
  if (history_fetch) history_fetch();
  const int nlocal = atom->nlocal;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0 || !setflag[type]) continue;
    if (!history_intact(type, bondstore[n])) continue;
    if (bondlist[n][0] < nlocal) cnt[bondlist[n][0]] += 1.0;
    if (bondlist[n][1] < nlocal) cnt[bondlist[n][1]] += 1.0;
  }
}

/* ----------------------------------------------------------------------
   the per-atom history copies are refreshed only before atoms migrate; single() (compute
   bond/local) needs the current state, so copy it once per step when asked
------------------------------------------------------------------------- */

void BondDEMLinkBase::sync_history_to_atoms()
{
  if (history_fetch) history_fetch();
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

// i, j come back ordered by ID (i lower); h receives the current history
int BondDEMLinkBase::history_of(int &i, int &j, double *h)
{
  sync_history_to_atoms();
  tagint *tag = atom->tag;
  if (DEMC::key_first(atom->darray[key_index], tag, j, i)) std::swap(i, j);
  int owner = i, other = j;
  if (owner >= atom->nlocal) std::swap(owner, other);
  int slot = -1;
  for (int m = 0; m < atom->num_bond[owner]; m++)
    if (atom->bond_atom[owner][m] == tag[other]) slot = m;
  if (slot < 0) return -1;
  for (int k = 0; k < nhistory; k++) h[k] = fix_bond_history->get_atom_value(owner, slot, k);
  if (h[0] < 1e-30) return -1;
  return slot;
}

/* ---------------------------------------------------------------------- */

void BondDEMLinkBase::write_restart(FILE *fp)
{
  BondBPM::write_restart(fp);
  fwrite(&max_stretch, sizeof(double), 1, fp);
  fwrite(&surface, sizeof(int), 1, fp);
  write_params(fp);
  // the breaks/local record keeps going after a restart
  int n = id_fix_breaks ? (int) strlen(id_fix_breaks) + 1 : 0;
  fwrite(&n, sizeof(int), 1, fp);
  if (n) {
    fwrite(id_fix_breaks, sizeof(char), n, fp);
    fwrite(&breaks_freq, sizeof(int), 1, fp);
  }
}

void BondDEMLinkBase::read_restart(FILE *fp)
{
  BondBPM::read_restart(fp);
  allocate();
  if (comm->me == 0) {
    utils::sfread(FLERR, &max_stretch, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &surface, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&max_stretch, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&surface, 1, MPI_INT, 0, world);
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

void *BondDEMLinkBase::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "dem/link") == 0) return (void *) static_cast<DEMC::LinkStyle *>(this);
  return nullptr;
}
