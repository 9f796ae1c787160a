/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   The base of the DEMCONCRETE link (bond) styles: BondBPM history, key-ordered evaluation of
   a host-and-device law over the bond list, breakage, per-DE accumulators, stiffness for fix
   dem/timestep, breaks/local records, restarts. Each style supplies a law (a traits struct of
   dem_link_laws.h, see compute_links) and its coefficients (BondDEMLinkTyped).
------------------------------------------------------------------------- */

#ifndef LMP_BOND_DEM_LINK_BASE_H
#define LMP_BOND_DEM_LINK_BASE_H

#include "atom.h"
#include "bond_bpm.h"
#include "dem_common.h"
#include "dem_lammps_compat.h"
#include "dem_link_style.h"
#include "domain.h"
#include "fix_bond_history.h"
#include "fix_dem_timestep.h"
#include "fix_store_local.h"
#include "force.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

// LAMMPS's FixBondHistory (4Feb2025 and 4Jul2026) copies the link states of its bond list
// (bondstore) to the atoms in pre_exchange only if post_neighbor has run since the last copy
// (updated_bond_flag).
// Writing a restart file during a run (restart N, or the write_restart command) calls that
// pre_exchange; the next re-neighbouring then skipped the copy and reloaded the states of the
// restart step, undoing every link increment since. The link styles write bondstore every step,
// so they set the flag after each force computation. (Read access to a protected member
// through a derived class's member pointer; no object of this type is made.)
struct BondHistoryFlag : public FixBondHistory {
  static int &of(FixBondHistory *f) { return f->*(&BondHistoryFlag::updated_bond_flag); }
};

namespace DEMC {
  class InterfaceLinks;
}

class BondDEMLinkBase : public BondBPM, public DEMC::LinkStyle {
  friend class DEMC::InterfaceLinks;    // the interface links' reference data (its history rows)

 public:
  BondDEMLinkBase(class LAMMPS *, int nhist, const char *history_id);
  ~BondDEMLinkBase() override;
  void settings(int, char **) override;
  void init_style() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void *extract(const char *, int &) override;

  void link_counts(double *cnt) const override;
  double link_elastic_energy() const override { return e_el_local; }
  void intact_links_per_atom(double *cnt) override;
  int surface_mode() const override { return surface; }
  void set_link_reference(int i, int m, double D0, double S) override;

  // for run style verlet/gpu: the history rows of the bond list (bondstore, contiguous,
  // history_size() doubles per bond) and the host side of a link event found on the device
  int history_size() const { return nhistory; }
  double **history_rows() { return fix_bond_history->bondstore; }
  // the rows now hold states the atoms' copies lack (as after compute_links): LAMMPS's next
  // pre_exchange must copy them (see BondHistoryFlag)
  void history_rows_updated() { BondHistoryFlag::of(fix_bond_history) = 1; }
  const char *breaks_fix_id() const { return id_fix_breaks; }
  // the counts and elastic energy of the last force evaluation, computed on the device
  void set_device_diagnostics(const double *cnt, double e_el)
  {
    for (int k = 0; k < DEMC::CNT_N; k++) counts_local[k] = cnt[k];
    e_el_local = e_el;
  }
  int breaks_period() const { return breaks_freq; }
  // run style verlet/gpu keeps the link history on the device between synchronisations that
  // need it; a host reader of the rows (single(), the per-DE intact-link count) asks for them
  // through this first (null: the host's rows are current)
  void set_history_fetch(std::function<void()> fetch) { history_fetch = std::move(fetch); }
  // the link states of the bond list to the atoms, at the end of a run (FixDEMLinkSync)
  void history_to_atoms()
  {
    if (fix_bond_history) fix_bond_history->pre_exchange();    // clears updated_bond_flag
  }
  void device_event(int n, int i1, int i2, int event, double time, const double *pos, int removed);
  // the links device_event() deleted since the last call, taken off atom->nbonds as LAMMPS
  // 4Jul2026's BondBPM does for the host's breaks (nothing under 4Feb2025); called by all ranks
  void count_device_breaks();

 protected:
  int surface;    // SurfaceMode for links without a stored reference
  int acc_index;
  int key_index;    // order keys (DEMC::atom_key_index)
  class FixDEMTimestep *fix_dt;
  class FixStoreLocal *fix_breaks;
  char *id_fix_breaks;
  int breaks_freq;
  double counts_local[DEMC::CNT_N];
  double e_el_local;
  bigint synced_step;
  std::function<void()> history_fetch;

  // reference state of a link found without one (made by create_bonds, a data file, ...)
  virtual void init_history(int type, double *h, double D0, double S) = 0;
  // 1 when the history h describes a cohesive (intact) link
  virtual bool history_intact(int type, const double *h) const = 0;
  virtual void write_params(FILE *) = 0;
  virtual void read_params(FILE *) = 0;
  virtual void allocate() = 0;

  // the reference state of every link without one, into the atoms' history (before the first
  // force evaluation of the links, through begin_links)
#if DEMC_LAMMPS_BPM_COMPUTE_FRAME
  void store_data() override;
#else
  void store_data();
#endif
  // the frame of every force evaluation of the links, as LAMMPS's own BPM styles do it in each
  // release: store_data() once and the bond list's history rows rebuilt, compression under bond
  // style hybrid; at the end the expansion and (4Jul2026) atom->nbonds less the links broken
  void begin_links();
  void end_links();
  void make_history_fix();
  void store_bond(int n, int i, int j);
  void no_slots_error();
  // coefficients read from a restart file that no bond_coeff would accept: kept per type until
  // a bond_coeff replaces them; the setup stops on those left
  std::map<int, std::string> restart_problems;
  void restart_params_error(int type, const std::string &problem)
  {
    if (!problem.empty()) restart_problems[type] = problem;
  }
  // link states that are not finite (a damaged restart file): stop at the setup
  void check_states();
  void sync_history_to_atoms();
  // without fix dem/timestep: the links' per-DE stiffness sums at a setup, and the check of the
  // fixed step against them
  std::vector<double> k6_fixed;
  void add_fixed_step_stiffness(int i, const demc::vec3 &n, double Kn, double Ks, double l,
                                double Kr, double Ktw)
  {
    const std::size_t need = 6 * (std::size_t) (atom->nlocal + atom->nghost);
    if (k6_fixed.size() < need) k6_fixed.resize(need, 0.0);
    demc::add_stiffness(&k6_fixed[6 * i], &k6_fixed[6 * i + 3], n, Kn, Ks, l, Kr, Ktw);
  }
  void check_fixed_step();
  void check_ghost_cutoff();
  void record_event(int event, int i1, int i2, double li, const demc::vec3 &n);
  // history slot of the link of owned DE i (or of j if i is a ghost) to DE j; -1 if none
  int history_of(int &i, int &j, double *h);

  /* ----------------------------------------------------------------------
     The step of every link of this style: the Law traits give
       Params, State (plain doubles, the bond history), Result,
       Result step(const Params &, const demc::PairKin &, State &, double dt,
                   int itype, int jtype)   (atom types of the lower- and higher-ID DE),
       int state_class(const Params &, const State &)   (a DEMC::LinkCount),
       void tally(double **acc, int i1, int i2, int nlocal, const Result &).
     Result must have F, Ti, Tj, Kn, Ks, Kr, Ktw, li, lj, n, e_el, event, removed.
  ------------------------------------------------------------------------- */
  // compute bond/local values of the link i-j of this type through Law::local (see
  // dem_link_laws.h), from the current history and the closest image of the partner
  template <class Law>
  double single_link(int type, int i, int j, double &fforce, const typename Law::Params &p)
  {
    fforce = 0.0;
    for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
    if (type <= 0) return 0.0;
    double h[demc::ANY_LINK_HISTORY];
    if (history_of(i, j, h) < 0) return 0.0;
    typename Law::State st;
    std::memcpy(&st, h, sizeof(st));
    demc::PairKin kin = demc::pair_kin(atom->x, atom->v, atom->omega, atom->radius, i, j);
    DEMC_MINIMUM_IMAGE(domain, kin.d.x, kin.d.y, kin.d.z);
    return Law::local(p, kin, st, atom->type[i], atom->type[j], svector, fforce);
  }

  template <class Law>
  void compute_links(int eflag, int vflag, const typename Law::Params *params)
  {
    using State = typename Law::State;
    static_assert(sizeof(State) % sizeof(double) == 0, "link history must be plain doubles");
    begin_links();
    ev_init(eflag, vflag);

    // during setup the forces of the current state are rebuilt without advancing any history,
    // so a continued run (or a restart) takes exactly the steps an uninterrupted run takes
    const bool setup = update->setupflag;
    if (setup) {
      check_ghost_cutoff();
      check_states();
    }
    const double dt = setup ? 0.0 : update->dt;

    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double **f = atom->f, **torque = atom->torque;
    double *radius = atom->radius;
    tagint *tag = atom->tag;
    double **acc = DEMC::atom_acc(lmp, acc_index);
    double **key = atom->darray[key_index];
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
      // identical arithmetic on both owners, whatever the atom numbering
      if (DEMC::key_first(key, tag, i2, i1)) std::swap(i1, i2);

      double *h = bondstore[n];
      if (h[0] < 1e-30 || std::isnan(h[0])) store_bond(n, i1, i2);
      State st;
      std::memcpy(&st, h, sizeof(State));
      const typename Law::Params &p = params[type];
      const demc::PairKin kin = demc::pair_kin(x, v, omega, radius, i1, i2);
      const auto r = Law::step(p, kin, st, dt, atom->type[i1], atom->type[i2]);

      if (!setup) {
        std::memcpy(h, &st, sizeof(State));
        Law::tally(acc, i1, i2, nlocal, r);
        if (r.event != demc::EV_NONE) {
          DEMC::tally_pair(acc, demc::event_column(r.event), i1, i2, nlocal, 1.0);
          if (fix_breaks && i1 < nlocal) record_event(r.event, i1, i2, r.li, r.n);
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
        demc::add3(f[i1], -r.F);
        demc::add3(torque[i1], r.Ti);
        if (fix_dt) fix_dt->add(i1, r.n, r.Kn, r.Ks, r.li, r.Kr, r.Ktw);
        else if (setup) add_fixed_step_stiffness(i1, r.n, r.Kn, r.Ks, r.li, r.Kr, r.Ktw);
      }
      if (newton_bond || i2 < nlocal) {
        demc::add3(f[i2], r.F);
        demc::add3(torque[i2], r.Tj);
        if (fix_dt) fix_dt->add(i2, r.n, r.Kn, r.Ks, r.lj, r.Kr, r.Ktw);
        else if (setup) add_fixed_step_stiffness(i2, r.n, r.Kn, r.Ks, r.lj, r.Kr, r.Ktw);
      }
      const double w = (i1 < nlocal ? 0.5 : 0.0) + (i2 < nlocal ? 0.5 : 0.0);
      counts_local[Law::state_class(p, st)] += w;
      e_el_local += w * r.e_el;
      if (evflag)
        ev_tally_xyz(i1, i2, nlocal, newton_bond, r.e_el, -r.F.x, -r.F.y, -r.F.z, -kin.d.x,
                     -kin.d.y, -kin.d.z);
    }
    end_links();
    // bondstore holds the current link states: the next re-neighbouring must copy them to the
    // atoms (a restart write's pre_exchange clears the flag, see BondHistoryFlag)
    BondHistoryFlag::of(fix_bond_history) = 1;
    if (setup && !fix_dt) check_fixed_step();
  }
};

}    // namespace LAMMPS_NS

#endif
