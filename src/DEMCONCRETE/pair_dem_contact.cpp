/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
------------------------------------------------------------------------- */

#include "pair_dem_contact.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "dem_citation.h"
#include "dem_common.h"
#include "dem_param_checks.h"
#include "demc/macro_micro.h"
#include "error.h"
#include "fix_dem_timestep.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace DEMC;

PairDEMContact::PairDEMContact(LAMMPS *lmp) :
    PairGranHookeHistory(lmp), acc_index(-1), key_index(-1), fix_dt(nullptr), ncontact_local(0.0),
    e_el_local(0.0), ntp1(0), restart_history(0)
{
  if (lmp->citeme) lmp->citeme->add(DEMC::cite_demconcrete);
  single_enable = 0;
  // defaults of the base class that our compute does not use
  kn = kt = gamman = gammat = xmu = 0.0;
  dampflag = 0;
  limit_damping = 0;
}

void PairDEMContact::settings(int narg, char **arg)
{
  if (narg != 0)
    error->all(FLERR, "Pair dem/contact takes no global settings, got {}", arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J micro E_mu rs phi_c [damping beta] [surface min|mean] [rolling br er btw etw]
   pair_coeff I J macro E nu phi_c [hentz a b c] [damping beta] [surface min|mean] [rolling ...]
------------------------------------------------------------------------- */

void PairDEMContact::coeff(int narg, char **arg)
{
  if (narg < 6)
    error->all(FLERR,
               "Pair dem/contact: got {} coefficients; expected pair_coeff I J micro|macro E "
               "rs|nu phi_c [keywords]",
               narg);
  require_si(lmp, "Pair dem/contact");
  if (!allocated) allocate();
  const int nt = atom->ntypes;
  if (ntp1 != nt + 1) {
    ntp1 = nt + 1;
    params.assign(ntp1 * ntp1, demc::ContactParams{});
  }

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, nt, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, nt, jlo, jhi, error);

  bool macro;
  if (strcmp(arg[2], "micro") == 0)
    macro = false;
  else if (strcmp(arg[2], "macro") == 0)
    macro = true;
  else
    error->all(FLERR, "Pair dem/contact: expected micro or macro, got {}", arg[2]);
  double E = utils::numeric(FLERR, arg[3], false, lmp);
  double second = utils::numeric(FLERR, arg[4], false, lmp);
  demc::ContactParams p{};
  p.tan_phi_c = tan_angle(FLERR, "Pair dem/contact: phi_c", arg[5], lmp);
  p.beta = 0.0;
  p.surface = demc::SURFACE_MIN;
  p.rolling = 0;
  p.roll = demc::MomentLaw{0.0, 0.0, 0.0, 0.0};
  if (!(E > 0.0)) error->all(FLERR, "Pair dem/contact: Young modulus must be > 0, got {}", arg[3]);

  demc::HentzConstants h{2.5, 2.0, 2.65};
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hentz") == 0) {
      if (!macro) error->all(FLERR, "Pair dem/contact: hentz a b c applies to macro only");
      if (iarg + 4 > narg) error->all(FLERR, "Pair dem/contact: hentz needs a b c");
      h.a = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      h.b = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      h.c = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(h.a > 0.0 && h.b > 0.0 && h.c > 0.0))
        error->all(FLERR, "Pair dem/contact: hentz constants must be > 0, got {} {} {}",
                   arg[iarg + 1], arg[iarg + 2], arg[iarg + 3]);
      iarg += 4;
    } else if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Pair dem/contact: damping needs a value");
      p.beta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(p.beta >= 0.0 && p.beta <= 1.0))
        error->all(FLERR, "Pair dem/contact: damping ratio must be in [0, 1], got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "surface") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Pair dem/contact: surface needs min or mean");
      if (strcmp(arg[iarg + 1], "min") == 0)
        p.surface = demc::SURFACE_MIN;
      else if (strcmp(arg[iarg + 1], "mean") == 0)
        p.surface = demc::SURFACE_MEAN;
      else
        error->all(FLERR, "Pair dem/contact: surface must be min or mean, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "rolling") == 0) {
      if (iarg + 5 > narg)
        error->all(FLERR, "Pair dem/contact: rolling needs 4 values beta_r eta_r beta_tw eta_tw, got {}",
                   narg - iarg - 1);
      static const char *const names[4] = {"beta_r", "eta_r", "beta_tw", "eta_tw"};
      double v[4];
      for (int m = 0; m < 4; m++) {
        v[m] = utils::numeric(FLERR, arg[iarg + 1 + m], false, lmp);
        if (!(v[m] >= 0.0 && std::isfinite(v[m])))
          error->all(FLERR,
                     "Pair dem/contact: rolling coefficients must be finite and >= 0, got {} for {}",
                     arg[iarg + 1 + m], names[m]);
      }
      p.rolling = 1;
      p.roll = demc::MomentLaw{v[0], v[1], v[2], v[3]};
      iarg += 5;
    } else {
      unknown_keyword(lmp, "Pair dem/contact", arg[iarg], "hentz, damping, surface, rolling");
    }
  }
  if (macro) {
    if (!demc::hentz_nu_admissible(h, second))
      error->all(FLERR,
                 "Pair dem/contact: nu = {} is outside the admissible range (-1, 1/a = {:.6g}) "
                 "of the Hentz constants a = {}, b = {}, c = {}",
                 arg[4], 1.0 / h.a, h.a, h.b, h.c);
    p.rs = demc::hentz_rs(h, second);
    p.E = demc::hentz_Emicro(h, E, second);
  } else {
    if (!(second >= 0.0)) error->all(FLERR, "Pair dem/contact: rs = Ks/Kn must be >= 0, got {}", arg[4]);
    p.rs = second;
    p.E = E;
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      param(i, j) = p;
      param(j, i) = p;
      setflag[i][j] = 1;
      restart_problems.erase({i, j});
      count++;
    }
  if (count == 0) error->all(FLERR, "Pair dem/contact: no type pair in range {} {}", arg[0], arg[1]);
}

void PairDEMContact::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair dem/contact requires atom style bpm/sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair dem/contact requires ghost velocities: use comm_modify vel yes");
  require_si(lmp, "Pair dem/contact");
  if (!restart_problems.empty()) {
    const auto &bad = *restart_problems.begin();
    error->all(FLERR,
               "Pair dem/contact: the restart file gives types {} {} {}; the file is damaged: "
               "give the coefficients again with pair_coeff {} {} after read_restart",
               bad.first.first, bad.first.second, bad.second, bad.first.first, bad.first.second);
  }
  // the rolling moments need 4 more history values per contact; without rolling the history
  // stays the shear force alone (memory, and restart files of runs without it)
  const int want = any_rolling() ? demc::CONTACT_STATE_SIZE : demc::CONTACT_SHEAR_STATE_SIZE;
  if (!fix_history && restart_history && restart_history != want)
    error->all(FLERR,
               "Pair dem/contact: the restart file's contacts keep {} history values each (rolling "
               "{}), the pair_coeff given after read_restart {}; keep rolling as it was in the run "
               "that wrote the file",
               restart_history, restart_history == demc::CONTACT_STATE_SIZE ? "on" : "off",
               want == demc::CONTACT_STATE_SIZE ? "switch it on" : "switch it off");
  if (fix_history && size_history != want)
    error->all(FLERR,
               "Pair dem/contact: rolling was {} after the contact history was created with {} "
               "values per contact; give every pair_coeff, rolling included, before the first run",
               want > size_history ? "switched on" : "switched off", size_history);
  size_history = want;
  PairGranHookeHistory::init_style();
  if (force->special_lj[1] != 0.0)
    error->all(FLERR,
               "Pair dem/contact must not act across links: use special_bonds lj 0 1 1 coul 1 1 1");
  acc_index = atom_acc_index(lmp);
  key_index = atom_key_index(lmp);
  assign_keys(lmp);
  remap_partners();
  fix_dt = nullptr;
  auto dtfix = modify->get_fix_by_style("^dem/timestep$");
  if (!dtfix.empty()) fix_dt = dynamic_cast<FixDEMTimestep *>(dtfix[0]);
}

// FixNeighHistory keeps the contact partners of each DE by atom ID between runs; a
// renumbering (reset_atoms id) since the last setup would attach each stored contact to the
// DE that now carries the old ID. Map them to the new IDs.
struct NeighHistoryPartners : public FixNeighHistory {
  static int *&count(FixNeighHistory *f) { return f->*(&NeighHistoryPartners::npartner); }
  static tagint **&ids(FixNeighHistory *f) { return f->*(&NeighHistoryPartners::partner); }
};

void PairDEMContact::remap_partners()
{
  double **key = atom->darray[key_index];
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<tagint> changed;    // (old ID, new ID) of my DEs
  for (int i = 0; i < nlocal; i++)
    if ((tagint) key[i][1] != tag[i]) {
      changed.push_back((tagint) key[i][1]);
      changed.push_back(tag[i]);
      key[i][1] = (double) tag[i];
    }
  int n = (int) changed.size(), any;
  MPI_Allreduce(&n, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any || !fix_history) return;
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int p = 0; p < comm->nprocs; p++) {
    displs[p] = total;
    total += counts[p];
  }
  std::vector<tagint> all(total);
  MPI_Allgatherv(changed.data(), n, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                 MPI_LMP_TAGINT, world);
  std::unordered_map<tagint, tagint> to_new;
  for (int k = 0; k < total; k += 2) to_new[all[k]] = all[k + 1];
  int *np = NeighHistoryPartners::count(fix_history);
  tagint **partner = NeighHistoryPartners::ids(fix_history);
  if (!np || !partner) return;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < np[i]; m++) {
      auto it = to_new.find(partner[i][m]);
      if (it != to_new.end()) partner[i][m] = it->second;
    }
}

void PairDEMContact::check_coeffs() const
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (!allocated || !setflag[i][i])
      error->all(FLERR,
                 "Pair dem/contact: no coefficients for atom type {} (pair_coeff {} {} ...); give "
                 "them for every type, e.g. pair_coeff * * macro E nu phi_c",
                 i, i, i);
}

double PairDEMContact::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "Pair dem/contact: no coefficients for atom types {} {}", i, j);
  return PairGranHookeHistory::init_one(i, j);
}

/* ---------------------------------------------------------------------- */

void PairDEMContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // during setup, rebuild the forces of the current state without advancing the history
  const bool setup = update->setupflag;
  const double dt = setup ? 0.0 : update->dt;

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;
  double **acc = atom_acc(lmp, acc_index);
  double **key = atom->darray[key_index];

  int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  ncontact_local = 0.0;
  e_el_local = 0.0;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      if (factor_lj == 0.0) continue;    // the pair is held by a link

      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double radsum = radius[i] + radius[j];
      double *hist = &allshear[size_history * jj];
      if (dx * dx + dy * dy + dz * dz >= radsum * radsum && !touch[jj]) continue;

      // the law runs with the lower-key DE first (bit-identical on every rank); the stored
      // shear force is the force on the list's j, negated when the roles swap
      const bool swap = key_first(key, tag, j, i);
      const int a = swap ? j : i, b = swap ? i : j;
      const double sg = swap ? -1.0 : 1.0;
      // the stored moments are those on the list's j too: the rolling moment changes sign with
      // the roles, the twisting moment does not (the normal turns with them)
      demc::ContactState cs{demc::vec3{sg * hist[0], sg * hist[1], sg * hist[2]},
                            demc::vec3{0.0, 0.0, 0.0}, 0.0};
      if (size_history == demc::CONTACT_STATE_SIZE) {
        cs.Mr = demc::vec3{sg * hist[3], sg * hist[4], sg * hist[5]};
        cs.Mt = hist[6];
      }
      const demc::PairKin kin = demc::pair_kin(x, v, omega, radius, a, b);
      double meff = rmass[a] * rmass[b] / (rmass[a] + rmass[b]);
      if (mask[a] & freeze_group_bit) meff = rmass[b];
      if (mask[b] & freeze_group_bit) meff = rmass[a];
      const demc::ContactResult r = demc::contact_step(param(type[a], type[b]), kin, meff, cs, dt);

      if (!setup) {
        hist[0] = sg * cs.Fs.x;
        hist[1] = sg * cs.Fs.y;
        hist[2] = sg * cs.Fs.z;
        if (size_history == demc::CONTACT_STATE_SIZE) {
          hist[3] = sg * cs.Mr.x;
          hist[4] = sg * cs.Mr.y;
          hist[5] = sg * cs.Mr.z;
          hist[6] = cs.Mt;
        }
        touch[jj] = r.touching;
        // newton on: this pair is computed once, by the owner of i; off: by both owners
        if (newton_pair) {
          acc[i][demc::ACC_WFRIC] += r.w_fric;
          acc[i][demc::ACC_WVISC] += r.w_damp;
        } else {
          tally_pair(acc, demc::ACC_WFRIC, a, b, nlocal, r.w_fric);
          tally_pair(acc, demc::ACC_WVISC, a, b, nlocal, r.w_damp);
        }
      }
      if (!r.touching) continue;

      if (newton_pair || a < nlocal) {
        demc::add3(f[a], -r.F);
        demc::add3(torque[a], r.Ti);
        if (fix_dt) fix_dt->add(a, r.n, r.Kn, r.Ks, r.li, r.Kr, r.Ktw);
      }
      if (newton_pair || b < nlocal) {
        demc::add3(f[b], r.F);
        demc::add3(torque[b], r.Tj);
        if (fix_dt) fix_dt->add(b, r.n, r.Kn, r.Ks, r.lj, r.Kr, r.Ktw);
      }
      const double w = newton_pair ? 1.0 : (a < nlocal ? 0.5 : 0.0) + (b < nlocal ? 0.5 : 0.0);
      ncontact_local += w;
      e_el_local += w * r.e_el;
      if (evflag)
        ev_tally_xyz(a, b, nlocal, newton_pair, r.e_el, 0.0, -r.F.x, -r.F.y, -r.F.z, -kin.d.x,
                     -kin.d.y, -kin.d.z);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairDEMContact::write_restart(FILE *fp)
{
  const int nt = atom->ntypes;
  for (int i = 1; i <= nt; i++)
    for (int j = i; j <= nt; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&param(i, j), sizeof(demc::ContactParams), 1, fp);
    }
}

void PairDEMContact::read_restart(FILE *fp)
{
  allocate();
  const int nt = atom->ntypes;
  ntp1 = nt + 1;
  params.assign(ntp1 * ntp1, demc::ContactParams{});
  for (int i = 1; i <= nt; i++)
    for (int j = i; j <= nt; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (comm->me == 0)
          utils::sfread(FLERR, &param(i, j), sizeof(demc::ContactParams), 1, fp, nullptr, error);
        MPI_Bcast(&param(i, j), sizeof(demc::ContactParams), MPI_BYTE, 0, world);
        param(j, i) = param(i, j);
        const std::string problem = param_problem(param(i, j));
        if (!problem.empty()) restart_problems[{i, j}] = problem;
      }
    }
  // the contact history in the file has as many values per contact as this says
  restart_history = any_rolling() ? demc::CONTACT_STATE_SIZE : demc::CONTACT_SHEAR_STATE_SIZE;
}

void *PairDEMContact::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "dem/contact") == 0) return (void *) this;
  return nullptr;
}
