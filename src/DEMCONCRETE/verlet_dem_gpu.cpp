/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   run style verlet/gpu: the DEM step on the device (see verlet_dem_gpu.h).
------------------------------------------------------------------------- */

#include "verlet_dem_gpu.h"

#include "atom.h"
#include "bond_dem_link_base.h"
#include "comm.h"
#include "dem_common.h"
#include "domain.h"
#include "dump_local.h"
#include "error.h"
#include "fix.h"
#include "fix_dem_damping.h"
#include "fix_dem_timestep.h"
#include "fix_gravity.h"
#include "fix_neigh_history.h"
#include "fix_nve_sphere.h"
#include "fix_setforce.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "pair_dem_contact.h"
#include "timer.h"
#include "update.h"

#include "gpu_dem/device.h"
#include "gpu_dem/engine.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <string>
#include <unordered_map>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// Read-only access to protected settings of LAMMPS classes that decide whether the device can
// run them: a pointer to a base member taken inside a derived class is a plain member pointer.
struct NeighborPeek : Neighbor {
  static constexpr int Neighbor::*p_must_check() { return &NeighborPeek::must_check; }
  static constexpr int Neighbor::*p_restart_check() { return &NeighborPeek::restart_check; }
  static constexpr std::vector<Fix *> Neighbor::*fixes() { return &NeighborPeek::fixchecklist; }
};
struct NVESpherePeek : FixNVESphere {
  static constexpr double FixNVESphere::*p_inertia() { return &NVESpherePeek::inertia; }
  static constexpr int FixNVESphere::*p_extra() { return &NVESpherePeek::extra; }
};
struct GravityPeek : FixGravity {
  static constexpr int FixGravity::*p_varflag() { return &GravityPeek::varflag; }
  static constexpr int FixGravity::*p_disable() { return &GravityPeek::disable; }
  static constexpr double FixGravity::*acc(int d)
  {
    return d == 0 ? &GravityPeek::xacc : d == 1 ? &GravityPeek::yacc : &GravityPeek::zacc;
  }
};
// a dump local that writes only the records of fixes (and their index): no DE state
struct DumpLocalPeek : DumpLocal {
  static constexpr int DumpLocal::*p_ncompute() { return &DumpLocalPeek::ncompute; }
  static constexpr int DumpLocal::*p_nfix() { return &DumpLocalPeek::nfix; }
  static constexpr char **DumpLocal::*p_id_fix() { return &DumpLocalPeek::id_fix; }
};
struct SetForcePeek : FixSetForce {
  static constexpr int FixSetForce::*p_varflag() { return &SetForcePeek::varflag; }
  static constexpr char *FixSetForce::*p_idregion() { return &SetForcePeek::idregion; }
  static constexpr int FixSetForce::*style(int d)
  {
    return d == 0 ? &SetForcePeek::xstyle : d == 1 ? &SetForcePeek::ystyle : &SetForcePeek::zstyle;
  }
  static constexpr double FixSetForce::*value(int d)
  {
    return d == 0 ? &SetForcePeek::xvalue : d == 1 ? &SetForcePeek::yvalue : &SetForcePeek::zvalue;
  }
};
// fix setforce's private style codes (fix_setforce.cpp): NONE 0, CONSTANT 1
constexpr int SETFORCE_NONE = 0, SETFORCE_CONSTANT = 1;

// the style name without an accelerator suffix (nve/sphere/gpu -> nve/sphere)
std::string base_style(const char *style)
{
  std::string s(style);
  if (s.size() > 4 && s.compare(s.size() - 4, 4, "/gpu") == 0) s.resize(s.size() - 4);
  return s;
}

uint64_t pair_key(tagint a, tagint b)
{
  if (b < a) std::swap(a, b);
  return ((uint64_t) a << 32) ^ (uint64_t) b;
}
}    // namespace

VerletDEMGPU::VerletDEMGPU(LAMMPS *lmp, int narg, char **arg) :
    Verlet(lmp, narg, arg), engine(nullptr), device(-1), deterministic(1), neigh_request(1),
    use_graph(1), neigh_device(false), device_rebuilt(false), links(nullptr),
    contacts(nullptr), fix_dt(nullptr), fix_special(nullptr), raw_wanted(false), acc_index(-1),
    sign_index(-1), ghosts(false), history_stale(false)
{
}

VerletDEMGPU::~VerletDEMGPU()
{
#ifdef DEMC_HAVE_CUDA
  delete engine;
#endif
}

/* ----------------------------------------------------------------------
   which styles the device runs; anything else is an error naming it
------------------------------------------------------------------------- */

void VerletDEMGPU::init()
{
  Verlet::init();
#ifndef DEMC_HAVE_CUDA
  error->all(FLERR,
             "Run style verlet/gpu (the gpu suffix): DEMCONCRETE was built without CUDA "
             "(DEM_ENABLE_CUDA=off or no nvcc); rebuild with CUDA or run without -sf gpu");
#else
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->rmass_flag)
    error->all(FLERR, "Run style verlet/gpu requires atom style bpm/sphere");
  if (domain->dimension != 3) error->all(FLERR, "Run style verlet/gpu is three-dimensional only");
  if (domain->triclinic) error->all(FLERR, "Run style verlet/gpu does not support triclinic boxes");
  if (force->kspace || force->angle || force->dihedral || force->improper)
    error->all(FLERR, "Run style verlet/gpu runs pair dem/contact and DEMCONCRETE link styles only");
  if (atom->nmax > 0 && atom->nlocal + atom->nghost > (1 << 30))
    error->all(FLERR, "Run style verlet/gpu: too many DEs on one rank");

  contacts = nullptr;
  if (force->pair) {
    contacts = dynamic_cast<PairDEMContact *>(force->pair);
    if (!contacts)
      error->all(FLERR, "Run style verlet/gpu cannot run pair style {} on the device; use pair "
                 "dem/contact or run without -sf gpu", force->pair_style);
  }
  links = nullptr;
  if (force->bond) {
    links = dynamic_cast<BondDEMLinkBase *>(force->bond);
    if (!links)
      error->all(FLERR, "Run style verlet/gpu cannot run bond style {} on the device; use a "
                 "DEMCONCRETE link style (dem/concrete, dem/steel, dem/interface, dem/link)",
                 force->bond_style);
    if (force->newton_bond)
      error->all(FLERR, "Run style verlet/gpu requires newton bond off (as create_links)");
  }
  if (domain->box_change && (domain->xperiodic || domain->yperiodic || domain->zperiodic))
    error->all(FLERR, "Run style verlet/gpu does not support a changing periodic box");

  // every fix must be one the device runs or one the host can serve at synchronisations;
  // classified before the device is looked for, so that a machine without one still says
  // what else the script would need changed
  const std::string unsupported = classify_fixes();
  classify_dumps();

  // the device: package gpu settings (our fix GPU, or LAMMPS's own GPU package fix)
  Fix *pkg = modify->get_fix_by_id("package_gpu");
  int ngpu = 0;
  deterministic = 1;
  if (pkg) {
    double *ng = (double *) pkg->extract("dem/ngpu", ngpu);
    int dim;
    double *det = (double *) pkg->extract("dem/deterministic", dim);
    double *nb = (double *) pkg->extract("dem/neigh", dim);
    double *gr = (double *) pkg->extract("dem/graph", dim);
    ngpu = ng ? (int) *ng : 0;
    if (det) deterministic = (int) *det;
    if (nb) neigh_request = (int) *nb;
    if (gr) use_graph = (int) *gr;
  }
  std::string why;
  int visible = gpu_dem::device_count(&why);
  if (visible == 0)
    error->one(FLERR, "Run style verlet/gpu: no CUDA device on rank {}: {}{}", comm->me, why,
               unsupported.empty() ? "" : "; besides, the script would need a change: " + unsupported);
  if (!unsupported.empty()) error->all(FLERR, unsupported);
  if (ngpu <= 0 || ngpu > visible) ngpu = visible;
  // ranks on the same node (by processor name) share its devices round-robin
  char name[MPI_MAX_PROCESSOR_NAME];
  int len = 0;
  MPI_Get_processor_name(name, &len);
  const int color = (int) (std::hash<std::string>()(std::string(name, len)) & 0x7fffffff);
  MPI_Comm node;
  MPI_Comm_split(world, color, comm->me, &node);
  int local_rank;
  MPI_Comm_rank(node, &local_rank);
  MPI_Comm_free(&node);
  const int want = local_rank % ngpu;
  if (!engine || device != want) {
    delete engine;
    engine = nullptr;
    try {
      engine = new gpu_dem::Engine(want);
    } catch (std::exception &e) {
      error->one(FLERR, "Run style verlet/gpu: cannot use CUDA device {}: {}", want, e.what());
    }
    device = want;
    if (comm->me == 0)
      utils::logmesg(lmp, "DEMCONCRETE: time steps on the GPU ({} device{} per node, rank 0 on "
                     "device {}: {}), {} accumulation, CUDA graphs {}\n", ngpu, ngpu > 1 ? "s" : "", device,
                     engine->device_name(), deterministic ? "deterministic" : "atomic",
                     use_graph ? "on" : "off");
  }
#endif
}

std::string VerletDEMGPU::classify_fixes()
{
  fix_dt = nullptr;
  fix_special = nullptr;
  diag_fixes.clear();
  raw_wanted = false;
  host_fixes.clear();
  const int per_step = INITIAL_INTEGRATE | POST_INTEGRATE | PRE_FORCE | PRE_REVERSE | POST_FORCE |
      FINAL_INTEGRATE | END_OF_STEP;
  for (auto &fix : modify->get_fix_list()) {
    const std::string style = base_style(fix->style);
    const int mask = modify->fmask[modify->find_fix(fix->id)];
    if (style == "nve/sphere" || style == "gravity" || style == "setforce" ||
        style == "freeze" || style == "dem/damping") {
      if (style == "gravity" || style == "setforce" || style == "freeze") diag_fixes.push_back(fix);
      if (style == "setforce" || style == "freeze") raw_wanted = true;
      continue;    // checked and turned into device operations in configure_engine()
    }
    if (style == "dem/timestep") {
      fix_dt = dynamic_cast<FixDEMTimestep *>(fix);
      continue;
    }
    if (style == "UPDATE_SPECIAL_BONDS") {
      fix_special = fix;    // its pre_force runs on the host at each synchronisation
      continue;
    }
    if (style == "STORE/LOCAL") {
      // publishes its records every N steps; N is known for the links' breaks/local record,
      // any other one is published every step
      int period = 1;
      if (links && links->breaks_fix_id() && strcmp(links->breaks_fix_id(), fix->id) == 0)
        period = links->breaks_period();
      host_fixes.push_back({fix, period, 1});
      continue;
    }
    if (!(mask & per_step)) continue;    // re-neighbouring and passive fixes run on the host
    if ((mask & per_step) == END_OF_STEP && fix->nevery > 0) {
      host_fixes.push_back({fix, fix->nevery, 0});
      // once per fix: its steps wait for the device and copy the whole state back
      if (comm->me == 0 && warned_host_fixes.insert(fix->id).second)
        error->warning(FLERR, "Run style verlet/gpu: fix {} ({}) runs on the host every {} steps; "
                       "each of those steps copies the DE state back from the device and costs "
                       "speed", fix->id, fix->style, fix->nevery);
      continue;
    }
    return fmt::format("Run style verlet/gpu cannot run fix {} (style {}) on the device; remove "
                       "it or run without -sf gpu", fix->id, fix->style);
  }
  return "";
}

// a dump of the breaks/local records only (dump local of f_ columns of fixes the host
// publishes from the link events) needs the events, not the DE state or the histories
void VerletDEMGPU::classify_dumps()
{
  dump_events_only.assign(output->ndump, 0);
  for (int i = 0; i < output->ndump; i++) {
    auto *d = dynamic_cast<DumpLocal *>(output->dump[i]);
    if (!d || d->*DumpLocalPeek::p_ncompute() != 0 || d->*DumpLocalPeek::p_nfix() == 0) continue;
    char **ids = d->*DumpLocalPeek::p_id_fix();
    bool only = true;
    for (int k = 0; k < d->*DumpLocalPeek::p_nfix() && only; k++)
      only = std::any_of(host_fixes.begin(), host_fixes.end(), [&](const HostFix &h) {
        return h.store_local && strcmp(h.fix->id, ids[k]) == 0;
      });
    dump_events_only[i] = only;
  }
}

#ifdef DEMC_HAVE_CUDA

/* ----------------------------------------------------------------------
   settings, fix operations (in the fixes' order) and coefficients for the device
------------------------------------------------------------------------- */

void VerletDEMGPU::configure_engine()
{
  gpu_dem::Settings s{};
  s.ntypes = atom->ntypes;
  s.ftm2v = force->ftm2v;
  s.inertia = 0.4;
  s.newton_pair = force->newton_pair;
  s.newton_bond = force->newton_bond;
  s.freeze_bit = contacts ? contacts->freeze_bit() : 0;
  s.trigger_sq = 0.25 * neighbor->skin * neighbor->skin;
  s.dt_fix = fix_dt ? 1 : 0;
  s.dt_groupbit = fix_dt ? fix_dt->groupbit : 0;
  if (fix_dt) {
    fix_dt->settings(s.safety, s.growth, s.dtmax, s.dtmin);
    double kemax = 0.0;
    fix_dt->guard_settings(s.guard, s.maxmove, kemax);
    if (kemax > 0.0)
      error->all(FLERR, "Run style verlet/gpu: fix dem/timestep keyword kemax is checked on the CPU "
                 "path only; remove kemax (the device checks guard and maxmove) or run without -sf gpu");
  }
  s.deterministic = deterministic;
  // the device finds the contact candidates itself where no ghost DEs are involved and where
  // LAMMPS's list excludes exactly the linked pairs: neigh_modify exclude, or special_bonds
  // weights other than lj 0 for 1-2 and non-zero for 1-3 / 1-4, keep the host's lists
  const double *sp = force->special_lj;
  neigh_why.clear();
  if (neigh_request && contacts) {
    if (comm->nprocs > 1 || atom->nghost > 0)
      neigh_why = "ghost DEs: several ranks or periodic boundaries";
    else if (neighbor->exclude)
      neigh_why = "neigh_modify exclude";
    else if (sp[1] != 0.0 || sp[2] == 0.0 || sp[3] == 0.0)
      neigh_why = "special_bonds lj other than 0 for 1-2 and non-zero for 1-3, 1-4";
  }
  neigh_device = neigh_request && contacts && neigh_why.empty();
  s.neigh_device = neigh_device ? 1 : 0;
  s.skin = neighbor->skin;
  s.use_graph = use_graph;

  std::vector<gpu_dem::Op> ops;
  int nve = 0;
  bool damping_seen = false;
  for (auto &fix : modify->get_fix_list()) {
    const std::string style = base_style(fix->style);
    gpu_dem::Op op{};
    op.groupbit = fix->groupbit;
    if (style == "nve/sphere") {
      auto f = dynamic_cast<FixNVESphere *>(fix);
      if (!f || f->*NVESpherePeek::p_extra() != 0)
        error->all(FLERR, "Run style verlet/gpu: fix {} (nve/sphere) with keyword update or disc is not supported on the device", fix->id);
      s.inertia = f->*NVESpherePeek::p_inertia();
      op.kind = gpu_dem::Op::NVE_SPHERE;
      nve++;
    } else if (style == "gravity") {
      auto f = dynamic_cast<FixGravity *>(fix);
      if (!f || f->*GravityPeek::p_varflag() != FixGravity::CONSTANT)
        error->all(FLERR, "Run style verlet/gpu: fix {} (gravity) with variables is not supported on the device", fix->id);
      if (f->*GravityPeek::p_disable()) continue;
      op.kind = gpu_dem::Op::GRAVITY;
      for (int d = 0; d < 3; d++) op.v[d] = f->*GravityPeek::acc(d);
    } else if (style == "setforce") {
      auto f = dynamic_cast<FixSetForce *>(fix);
      if (!f || f->*SetForcePeek::p_varflag() != SETFORCE_CONSTANT || f->*SetForcePeek::p_idregion())
        error->all(FLERR, "Run style verlet/gpu: fix {} (setforce) with variables or a region is not supported on the device", fix->id);
      op.kind = gpu_dem::Op::SETFORCE;
      for (int d = 0; d < 3; d++) {
        op.set[d] = f->*SetForcePeek::style(d) != SETFORCE_NONE;
        op.v[d] = f->*SetForcePeek::value(d);
      }
    } else if (style == "freeze") {
      op.kind = gpu_dem::Op::FREEZE;
    } else if (style == "dem/damping") {
      damping_seen = true;
      op.kind = gpu_dem::Op::DAMPING;
      op.lambda = dynamic_cast<FixDEMDamping *>(fix)->damping_lambda();
    } else {
      continue;
    }
    if ((op.kind == gpu_dem::Op::SETFORCE || op.kind == gpu_dem::Op::FREEZE) && damping_seen &&
        comm->me == 0 && warned_host_fixes.insert("damping before " + std::string(fix->id)).second)
      error->warning(FLERR, "Run style verlet/gpu: fix {} ({}) comes after fix dem/damping; the "
                     "force it reports excludes the damping force (on the CPU it includes it)",
                     fix->id, style);
    ops.push_back(op);
  }
  if (nve > 1 && comm->me == 0)
    error->warning(FLERR, "Run style verlet/gpu: {} fixes nve/sphere; DEs in several of their groups are integrated several times, as on the CPU", nve);

  std::vector<demc::AnyLinkParams> lp(atom->nbondtypes + 1, demc::AnyLinkParams{});
  if (links)
    for (int t = 1; t <= atom->nbondtypes; t++) links->device_params(t, lp[t]);
  std::vector<demc::ContactParams> cp((atom->ntypes + 1) * (atom->ntypes + 1), demc::ContactParams{});
  if (contacts) cp = contacts->contact_table();
  // the device keeps the shear force of a contact only, not its rolling moments
  if (contacts && contacts->any_rolling())
    error->all(FLERR, "Run style verlet/gpu: pair dem/contact with rolling runs on the CPU only; "
                      "run without -sf gpu, or give the pair_coeff without the rolling keyword");
  try {
    engine->configure(s, ops, lp, cp);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
  acc_index = DEMC::atom_acc_index(lmp);
  int flag, cols;
  sign_index = atom->find_custom("demc_dsign", flag, cols);
}

/* ----------------------------------------------------------------------
   the host state onto the device: DEs, links (bond list order), contact candidates
   (neighbour list order, the order the CPU pair loop visits them)
------------------------------------------------------------------------- */

void VerletDEMGPU::upload_all()
{
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  tagint *tag = atom->tag;
  ghosts = comm->nprocs > 1 || atom->nghost > 0;

  if (sign_index < 0) zero_sign.assign(nlocal > 0 ? nlocal : 1, 0);
  int *dsign = sign_index >= 0 ? atom->ivector[sign_index] : zero_sign.data();
  double **acc = DEMC::atom_acc(lmp, acc_index);
  // the order keys of the CPU styles: each pair's arithmetic with the lower-key DE first
  double **key = links || contacts ? atom->darray[DEMC::atom_key_index(lmp)] : nullptr;

  // contact candidates: a is the lower-key DE (the CPU law's i), or with contact detection
  // on the device the lower local index, the list then sorted by (a, b) as the device builds it
  struct Cand {
    int a, b, own, touch, linked, i, jj;
    double fs[3];
  };
  std::vector<Cand> cands;
  if (contacts) {
    NeighList *list = contacts->list;
    FixNeighHistory *fh = contacts->history_fix();
    double *special_lj = force->special_lj;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        int j = jlist[jj];
        Cand c;
        c.linked = special_lj[(j >> SBBITS) & 3] == 0.0;
        j &= NEIGHMASK;
        const bool swap = neigh_device ? j < i : DEMC::key_first(key, tag, j, i);
        const double sg = swap ? -1.0 : 1.0;
        const double *h = &fh->firstvalue[i][3 * jj];
        c.a = swap ? j : i;
        c.b = swap ? i : j;
        c.own = swap ? 0 : 1;
        for (int k = 0; k < 3; k++) c.fs[k] = sg * h[k];
        c.touch = fh->firstflag[i][jj];
        c.i = i;
        c.jj = jj;
        cands.push_back(c);
      }
    }
  }
  if (neigh_device)
    std::sort(cands.begin(), cands.end(),
              [](const Cand &x, const Cand &y) { return x.a < y.a || (x.a == y.a && x.b < y.b); });
  const std::size_t ncand = cands.size();
  std::vector<int> ca(ncand), cb(ncand), linked(ncand);
  c_i.resize(ncand);
  c_jj.resize(ncand);
  c_owner_is_a.resize(ncand);
  c_fs.resize(3 * ncand);
  c_touch.resize(ncand);
  // linked candidates by local indices (the bond list's closest images), and by atom IDs for
  // a bond end that is a ghost image the list holds under another index
  std::unordered_map<uint64_t, int> linked_local, linked_tags;
  for (std::size_t c = 0; c < ncand; c++) {
    const Cand &q = cands[c];
    ca[c] = q.a;
    cb[c] = q.b;
    linked[c] = q.linked;
    c_i[c] = q.i;
    c_jj[c] = q.jj;
    c_owner_is_a[c] = q.own;
    for (int k = 0; k < 3; k++) c_fs[3 * c + k] = q.fs[k];
    c_touch[c] = q.touch;
    if (q.linked) {
      linked_local[pair_key(q.a, q.b)] = (int) c;
      linked_tags[pair_key(tag[q.a], tag[q.b])] = (int) c;
    }
  }
  device_rebuilt = false;

  // links
  const int nb = links ? neighbor->nbondlist : 0;
  const int nh = links ? links->history_size() : 0;
  l_i1.assign(nb, 0);
  l_i2.assign(nb, 0);
  std::vector<int> ltype(nb), lcand(nb, -1);
  double **bondstore = links ? links->history_rows() : nullptr;
  for (int n = 0; n < nb; n++) {
    int i1 = neighbor->bondlist[n][0], i2 = neighbor->bondlist[n][1];
    if (DEMC::key_first(key, tag, i2, i1)) std::swap(i1, i2);    // as the link styles
    l_i1[n] = i1;
    l_i2[n] = i2;
    ltype[n] = neighbor->bondlist[n][2];
    if (ltype[n] > 0) {
      demc::AnyLinkParams p;
      if (!links->device_params(ltype[n], p))
        error->one(FLERR, "Run style verlet/gpu: link type {} has no coefficients", ltype[n]);
      auto il = linked_local.find(pair_key(i1, i2));
      if (il != linked_local.end()) {
        lcand[n] = il->second;
      } else {
        auto it = linked_tags.find(pair_key(tag[i1], tag[i2]));
        if (it != linked_tags.end()) lcand[n] = it->second;
      }
    }
  }

  // LAMMPS's positions of its last build: the device's displacement check counts from them
  double **xh = neighbor->dist_check ? neighbor->get_xhold() : nullptr;
  try {
    engine->upload_atoms(nlocal, nall, atom->x[0], atom->v[0], atom->omega[0], atom->f[0],
                         atom->torque[0], atom->radius, atom->rmass, atom->type, atom->mask,
                         nlocal ? acc[0] : nullptr, dsign, xh && nlocal ? xh[0] : nullptr);
    engine->upload_contacts((int) ca.size(), ca.data(), cb.data(), c_owner_is_a.data(),
                            c_fs.data(), c_touch.data(), linked.data());
    engine->upload_links(nb, l_i1.data(), l_i2.data(), ltype.data(),
                         nb ? bondstore[0] : nullptr, nh, lcand.data());
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {} (device memory in use {:.1f} MB for {} DEs)",
               e.what(), engine->memory_bytes() / 1.0e6, nall);
  }
}

/* ----------------------------------------------------------------------
   the device state back into LAMMPS: DEs, link and contact histories, link events
------------------------------------------------------------------------- */

void VerletDEMGPU::sync_host()
{
  const int nlocal = atom->nlocal;
  int *dsign = sign_index >= 0 ? atom->ivector[sign_index] : zero_sign.data();
  double **acc = DEMC::atom_acc(lmp, acc_index);
  try {
    engine->download_atoms(atom->x[0], atom->v[0], atom->omega[0], atom->f[0], atom->torque[0],
                           nlocal ? acc[0] : nullptr, dsign);
    history_stale = true;
    fetch_link_history();
    if (contacts && !device_rebuilt) engine->download_contacts(c_fs.data(), c_touch.data());
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
  // the host's contact history, while the device list is still the host's (after a rebuild
  // on the device, reneighbor() hands it over)
  if (contacts && !device_rebuilt) {
    FixNeighHistory *fh = contacts->history_fix();
    for (std::size_t c = 0; c < c_i.size(); c++) {
      const double sg = c_owner_is_a[c] ? 1.0 : -1.0;
      double *h = &fh->firstvalue[c_i[c]][3 * c_jj[c]];
      for (int k = 0; k < 3; k++) h[k] = sg * c_fs[3 * c + k];
      fh->firstflag[c_i[c]][c_jj[c]] = c_touch[c];
    }
  }
  process_events();
}

// the DE state only; the link history stays on the device until a reader asks for it
// (fetch_link_history), the contact history until the next full synchronisation
void VerletDEMGPU::sync_state()
{
  int *dsign = sign_index >= 0 ? atom->ivector[sign_index] : zero_sign.data();
  double **acc = DEMC::atom_acc(lmp, acc_index);
  try {
    engine->download_atoms(atom->x[0], atom->v[0], atom->omega[0], atom->f[0], atom->torque[0],
                           atom->nlocal ? acc[0] : nullptr, dsign);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
  history_stale = links != nullptr;
  process_events();
}

void VerletDEMGPU::fetch_link_history()
{
  if (!history_stale) return;
  history_stale = false;
  if (!links || !neighbor->nbondlist) return;
  try {
    engine->download_link_history(links->history_rows()[0], links->history_size());
    links->history_rows_updated();
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
}

// the link events found on the device since the last synchronisation, into LAMMPS: deletion
// from the bond arrays, breaks/local records (the DE state itself is not needed)
void VerletDEMGPU::process_events()
{
  std::vector<gpu_dem::Event> ev;
  try {
    engine->download_events(ev);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
  // events in the order the CPU finds them: by step, then by bond-list entry
  std::stable_sort(ev.begin(), ev.end(), [](const gpu_dem::Event &a, const gpu_dem::Event &b) {
    return a.time < b.time || (a.time == b.time && a.link < b.link);
  });
  for (auto &e : ev)
    links->device_event(e.link, l_i1[e.link], l_i2[e.link], e.event, e.time, e.pos, e.removed);
  // the neighbour lists forget the links just deleted (as its pre_force does on the CPU)
  if (fix_special && !ev.empty()) fix_special->pre_force(0);
}

// the device's link and contact counts and energies (read before any re-upload clears them)
void VerletDEMGPU::read_device_diagnostics(DeviceDiag &dd)
{
  try {
    engine->diagnostics(dd.counts, dd.link_energy, dd.contacts, dd.contact_energy);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
}

void VerletDEMGPU::ForcesByTag::restore(Atom *atom) const
{
  for (std::size_t k = 0; k < tag.size(); k++) {
    const int i = atom->map(tag[k]);
    if (i < 0 || i >= atom->nlocal) continue;    // migrated (several ranks re-neighbour only before forces)
    for (int w = 0; w < 3; w++) {
      atom->f[i][w] = f[3 * k + w];
      atom->torque[i][w] = t[3 * k + w];
    }
  }
}

// the forces of this step before the device's fix operations (setforce / freeze report them)
void VerletDEMGPU::keep_raw_forces()
{
  const std::size_t n3 = 3 * (std::size_t) (atom->nlocal + atom->nghost);
  raw.f.resize(n3);
  raw.t.resize(n3);
  engine->download_forces(raw.f.data(), raw.t.data(), nullptr, nullptr);
  raw.tag.assign(atom->tag, atom->tag + atom->nlocal);    // a handover may reorder the DEs
}

// what LAMMPS's computes and outputs read besides the state: link and contact counts and
// energies (from device reductions), or, where this step tallies energies or the virial
// (eflag/vflag: pe, press, ...) or setforce / freeze need the forces before them and the
// device's were not kept, the styles' own re-evaluation on the host; fix outputs; the forces
// left in atom->f are the device's
void VerletDEMGPU::diagnostic_pass(bool host_eval, const DeviceDiag &dd, bool raw_kept)
{
  if (host_eval) {
    update->setupflag = 1;    // the styles rebuild forces without advancing any history
    force_clear();
    if (force->pair) force->pair->compute(eflag, vflag);
    if (atom->molecular && force->bond) force->bond->compute(eflag, vflag);
    update->setupflag = 0;
    if (force->newton) comm->reverse_comm();    // as Verlet does before post_force
  } else {
    if (links) links->set_device_diagnostics(dd.counts, dd.link_energy);
    if (contacts) contacts->set_device_diagnostics(dd.contacts, dd.contact_energy);
  }
  // the step's own forces (a host re-evaluation sees the end-of-step velocities instead)
  if (raw_kept) raw.restore(atom);
  for (auto &fix : diag_fixes) fix->post_force(vflag);
  try {
    engine->download_forces(atom->f[0], atom->torque[0], nullptr, nullptr);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
}

/* ---------------------------------------------------------------------- */

void VerletDEMGPU::setup(int flag)
{
  Verlet::setup(flag);
  to_device();
}

void VerletDEMGPU::setup_minimal(int flag)
{
  Verlet::setup_minimal(flag);
  to_device();
}

// after a setup: the engine's settings, the state and the current step size onto the device
void VerletDEMGPU::to_device()
{
  configure_engine();
  upload_all();
  history_stale = false;
  if (links) links->set_history_fetch([this]() { fetch_link_history(); });
  if (comm->me == 0)
    utils::logmesg(lmp, "DEMCONCRETE: device memory {:.1f} MB on rank 0 ({:.0f} bytes per DE, {} links, {} contact candidates)\n",
                   engine->memory_bytes() / 1.0e6, engine->memory_bytes() / std::max(1.0, (double) atom->nlocal),
                   neighbor->nbondlist, c_i.size());
  if (comm->me == 0)
    utils::logmesg(lmp, "DEMCONCRETE: contact detection {}{}{}\n",
                   neigh_device ? "on the device" : "on the host",
                   neigh_why.empty() ? "" : " (", neigh_why.empty() ? "" : neigh_why + ")");
  try {
    engine->set_clock(update->dt, update->atime, update->atimestep, update->ntimestep);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
}

// LAMMPS's clock as the device advanced it (adaptive step): the bookkeeping of fix
// dem/timestep's change_dt, whose Update::update_time the device did at each change
void VerletDEMGPU::check_step(const gpu_dem::StepStatus &st)
{
  if (st.ntimestep != update->ntimestep)
    error->one(FLERR, "Run style verlet/gpu: the device is at step {} and LAMMPS at step {}",
               st.ntimestep, update->ntimestep);
}

void VerletDEMGPU::apply_clock(const gpu_dem::StepStatus &st)
{
  check_step(st);
  update->atime = st.atime;
  update->atimestep = st.atimestep;
  if (st.dt != update->dt) {
    // the device changed the step at the end of step atimestep, as the CPU fix would have:
    // LAMMPS's hooks (time-based dump schedule) see that step, as on the CPU
    const bigint now = update->ntimestep;
    update->ntimestep = st.atimestep;
    FixDEMTimestep::set_step(lmp, st.dt);
    update->ntimestep = now;
  }
}

// several ranks (or ghosts): each device found the stable step of its own DEs at the end of
// this step; LAMMPS's step is the smallest of them (fix dem/timestep's MPI_Allreduce), and a
// device that found another one takes the agreed clock before the next step starts
void VerletDEMGPU::agree_clock(const gpu_dem::StepStatus &st)
{
  check_step(st);
  // a device whose DEs are all in free flight kept the step: it does not vote (as the CPU
  // fix keeps the step only where the global critical time is free flight)
  double mine = fix_dt && st.tc >= 1.0e299 ? 1.0e300 : st.dt, dt = mine;
  MPI_Allreduce(&mine, &dt, 1, MPI_DOUBLE, MPI_MIN, world);
  if (dt >= 1.0e299) dt = update->dt;
  FixDEMTimestep::change_dt(lmp, dt);    // LAMMPS's own bookkeeping (update_time, reset_dt)
  if (st.dt != update->dt || st.atime != update->atime || st.atimestep != update->atimestep) {
    try {
      engine->set_clock(update->dt, update->atime, update->atimestep, update->ntimestep);
    } catch (std::exception &e) {
      error->one(FLERR, "Run style verlet/gpu: {}", e.what());
    }
  }
}

// link events pile up on the device between synchronisations: hand them over while the
// buffer is at most half full (the device stops with an error if it overflows)
void VerletDEMGPU::drain_events(const gpu_dem::StepStatus &st)
{
  if (st.nevents > engine->event_capacity() / 2) process_events();
}

// Neighbor::decide(), first part: a fix or a restart file asks for re-neighbouring now
bool VerletDEMGPU::forced_reneighbor()
{
  if (!(neighbor->*NeighborPeek::p_must_check())) return false;
  const bigint n = update->ntimestep;
  if (neighbor->*NeighborPeek::p_restart_check() && n == output->next_restart) return true;
  for (auto &ifix : neighbor->*NeighborPeek::fixes())
    if (n == ifix->next_reneighbor) return true;
  return false;
}

// Neighbor::decide(), second part: a check of the displacements is due (every / delay)
bool VerletDEMGPU::check_due()
{
  neighbor->ago++;
  return neighbor->ago >= neighbor->delay && neighbor->ago % neighbor->every == 0 &&
      !neighbor->build_once;
}

// the re-neighbouring of Verlet::run, on the host; after contact detection on the device, the
// device's contact history goes into the new neighbour list
void VerletDEMGPU::reneighbor()
{
  std::vector<int> a, b, touch;
  std::vector<double> fs;
  const bool handover = device_rebuilt && contacts;
  if (handover) {
    try {
      engine->download_contact_list(a, b, fs, touch);
    } catch (std::exception &e) {
      error->one(FLERR, "Run style verlet/gpu: {}", e.what());
    }
    // local indices change below: the pairs by atom IDs
    for (auto &k : a) k = (int) atom->tag[k];
    for (auto &k : b) k = (int) atom->tag[k];
  }
  const int sortflag = atom->sortfreq > 0;
  sync_host();
  // the forces of the last step start the next one (the first half kick) but are not moved by
  // migration or sorting (AtomVec::copy): kept by atom ID across them
  const int nold = atom->nlocal;
  ForcesByTag kept;
  kept.tag.assign(atom->tag, atom->tag + nold);
  if (nold) {
    kept.f.assign(atom->f[0], atom->f[0] + 3 * (std::size_t) nold);
    kept.t.assign(atom->torque[0], atom->torque[0] + 3 * (std::size_t) nold);
  }
  if (modify->n_pre_exchange) modify->pre_exchange();
  domain->pbc();
  if (domain->box_change) {
    domain->reset_box();
    comm->setup();
    if (neighbor->style) neighbor->setup_bins();
  }
  comm->exchange();
  if (sortflag && update->ntimestep >= atom->nextsort) atom->sort();
  comm->borders();
  kept.restore(atom);
  if (modify->n_pre_neighbor) modify->pre_neighbor();
  neighbor->build(1);
  if (modify->n_post_neighbor) modify->post_neighbor();
  if (handover) write_contact_history(a, b, fs, touch);
  upload_all();
}

// the device's contacts (pairs by atom ID, history in a -> b orientation) into fix
// NEIGH_HISTORY's per-neighbour arrays of the new host list; pairs it does not hold are cleared
void VerletDEMGPU::write_contact_history(const std::vector<int> &a, const std::vector<int> &b,
                                         const std::vector<double> &fs,
                                         const std::vector<int> &touch)
{
  std::unordered_map<uint64_t, std::size_t> held;
  for (std::size_t c = 0; c < a.size(); c++)
    if (touch[c] || fs[3 * c] != 0.0 || fs[3 * c + 1] != 0.0 || fs[3 * c + 2] != 0.0)
      held[pair_key(a[c], b[c])] = c;
  tagint *tag = atom->tag;
  NeighList *list = contacts->list;
  FixNeighHistory *fh = contacts->history_fix();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *h = &fh->firstvalue[i][3 * jj];
      auto it = held.find(pair_key(tag[i], tag[j]));
      if (it == held.end()) {
        fh->firstflag[i][jj] = 0;
        h[0] = h[1] = h[2] = 0.0;
        continue;
      }
      const std::size_t c = it->second;
      const double sg = a[c] == tag[i] ? 1.0 : -1.0;
      fh->firstflag[i][jj] = touch[c];
      for (int k = 0; k < 3; k++) h[k] = sg * fs[3 * c + k];
    }
  }
}

// contact detection on the device, with LAMMPS's neighbour bookkeeping
void VerletDEMGPU::device_rebuild()
{
  int bad = -1, nc = 0;
  try {
    nc = engine->rebuild_contacts(bad);
  } catch (std::exception &e) {
    error->one(FLERR, "Run style verlet/gpu: {}", e.what());
  }
  if (nc < 0) {    // the search's errors, reported as the step's status reports them
    gpu_dem::StepStatus st{};
    st.error = nc == -1 ? 3 : 4;
    st.error_index = bad;
    check_status(st);
  }
  neighbor->ago = 0;
  neighbor->ncalls++;
  neighbor->lastcall = update->ntimestep;
  device_rebuilt = true;
}

void VerletDEMGPU::exchange_ghost_kinematics()
{
  engine->download_owned_kinematics(atom->x[0], atom->v[0], atom->omega[0]);
  comm->forward_comm();
  engine->upload_ghost_kinematics(atom->x[0], atom->v[0], atom->omega[0]);
}

// ghost contributions (newton on) to their owners, forces and stiffness sums
void VerletDEMGPU::reverse_ghost_forces()
{
  if (!force->newton) return;
  const int nall = atom->nlocal + atom->nghost;
  std::vector<double> kt(3 * nall, 0.0), kr(3 * nall, 0.0);
  engine->download_forces(atom->f[0], atom->torque[0], kt.data(), kr.data());
  comm->reverse_comm();
  if (fix_dt) {
    // the fix's reverse communication works on its per-DE sums (translation, rotation)
    double **k6 = fix_dt->stiffness();
    for (int i = 0; i < nall; i++)
      for (int w = 0; w < 3; w++) {
        k6[i][w] = kt[3 * i + w];
        k6[i][3 + w] = kr[3 * i + w];
      }
    comm->reverse_comm(fix_dt);
    for (int i = 0; i < nall; i++)
      for (int w = 0; w < 3; w++) {
        kt[3 * i + w] = k6[i][w];
        kr[3 * i + w] = k6[i][3 + w];
      }
  }
  engine->upload_forces(atom->f[0], atom->torque[0], kt.data(), kr.data());
}

// the errors of fix dem/timestep found by the device reduction
void VerletDEMGPU::check_status(const gpu_dem::StepStatus &st)
{
  if (st.error == 1)
    error->one(FLERR, "Fix dem/timestep: DE {} has a negative or NaN stiffness sum; check the "
               "link and contact coefficients", atom->tag[st.error_index]);
  if (st.error == 2)    // one: only the ranks whose device saw it get here
    error->one(FLERR, "Fix dem/timestep: the stable time step fell below min (set by DE {})",
               atom->tag[st.error_index]);
  if (st.error == 3)
    error->one(FLERR, "Run style verlet/gpu: DE {} has more than 64 contact candidates within "
               "its radius sum plus the neighbor skin {}; use a smaller skin or package gpu neigh no",
               atom->tag[st.error_index], neighbor->skin);
  if (st.error == 4)
    error->one(FLERR, "Run style verlet/gpu: DE {} has a non-finite or runaway position",
               atom->tag[st.error_index]);
  if (st.error == 5 && fix_dt) {    // the local index holds until the host re-neighbours
    const double *e = st.error_state;
    fix_dt->runaway_error(atom->tag[st.error_index], st.error_step, e, e + 3, e + 6,
                          atom->radius[st.error_index], e[9]);
  }
}

// the device's status after the queued work (waits for it), its errors stopped as LAMMPS errors
gpu_dem::StepStatus VerletDEMGPU::read_status()
{
  const gpu_dem::StepStatus st = engine->status();
  timer->stamp(Timer::PAIR);
  check_status(st);
  return st;
}

// what the host must see at the end of step n: the whole state (output, host end_of_step
// fixes, the last step of the run), only the link events (a breaks/local record due), nothing
int VerletDEMGPU::sync_step(bigint n)
{
  if (n == update->laststep || n == output->next_restart) return SYNC_FULL;
  // energies or the virial tallied: the styles re-evaluate on the host from the histories
  const int state = eflag || vflag ? SYNC_FULL : SYNC_STATE;
  int kind = SYNC_NONE;
  if (n == output->next_dump_any) {
    for (int i = 0; i < output->ndump; i++)
      if (output->next_dump[i] == n)
        kind = std::max(kind, dump_events_only[i] ? (int) SYNC_EVENTS : (int) SYNC_FULL);
    if (kind == SYNC_NONE) kind = SYNC_FULL;    // a dump by simulation time
  }
  // thermo (or any other output LAMMPS schedules) reads the DE state and the device's counts
  if (n == output->next_thermo || (n == output->next && kind == SYNC_NONE))
    kind = std::max(kind, state);
  for (auto &h : host_fixes)
    if (n % h.period == 0)
      kind = std::max(kind, h.store_local ? (int) SYNC_EVENTS : state);
  return kind;
}

void VerletDEMGPU::run(int n)
{
  // the host reads the device's status only where it must decide something: a displacement
  // check (neigh_modify every/delay), a forced re-neighbouring, a synchronised step; the other
  // steps are queued on the device back to back
  const bool clock_every_step = output->any_time_dumps != 0;    // output->next depends on dt
  bool started = false;    // the first half of the coming step is already on the device
  int i = 0;
  if (n > 0 && timer->check_timeout(0)) {
    update->nsteps = 0;
    return;
  }
  while (i < n) {
    gpu_dem::StepStatus st{};
    try {
      timer->stamp();
      if (!started) engine->begin_step();
      started = false;
      const bigint ntimestep = ++update->ntimestep;
      ev_set(ntimestep);

      const bool forced = forced_reneighbor();
      const bool due = !forced && check_due();
      bool host_build = forced, device_build = false;
      if (forced || due || clock_every_step) {
        st = read_status();
        apply_clock(st);
        drain_events(st);
        if (due) {
          int flag = neighbor->dist_check == 0 ? 1 : st.reneighbor, all = 0;
          MPI_Allreduce(&flag, &all, 1, MPI_INT, MPI_MAX, world);
          if (all) (neigh_device ? device_build : host_build) = true;
          // Neighbor::check_distance's count of builds due at the first allowed check
          if (all && neighbor->dist_check &&
              neighbor->ago == std::max(neighbor->every, neighbor->delay))
            neighbor->ndanger++;
        }
      }
      if (host_build) {
        timer->stamp();
        reneighbor();
        timer->stamp(Timer::NEIGH);
      } else if (device_build) {
        timer->stamp();
        device_rebuild();
        timer->stamp(Timer::NEIGH);
      } else if (ghosts) {
        timer->stamp();
        exchange_ghost_kinematics();
        timer->stamp(Timer::COMM);
      }

      timer->stamp();
      int sync = sync_step(ntimestep);
      // a synchronised step with setforce / freeze: the forces before them are kept
      const bool raw_kept = raw_wanted && sync >= SYNC_STATE;
      if (ghosts || raw_kept) {    // the force phase split where the host steps in
        engine->compute_forces();
        if (ghosts) reverse_ghost_forces();
        if (raw_kept) keep_raw_forces();
        engine->finish_step();
      } else {
        engine->forces_and_finish();
      }
      i++;
      const bool stop = i < n && timer->check_timeout(i);
      if (stop) {
        update->nsteps = i;
        sync = SYNC_FULL;
      }
      if (ghosts) {    // every step: the ranks agree on the next step size first
        st = read_status();
        agree_clock(st);
        drain_events(st);
      }
      if (sync == SYNC_NONE && i < n) {
        engine->begin_step();
        started = true;
        timer->stamp(Timer::PAIR);
        continue;
      }
      if (!ghosts) {
        st = read_status();
        apply_clock(st);
      }

      if (sync == SYNC_EVENTS) {
        // a breaks/local record is due: the events are enough
        timer->stamp();
        process_events();
        if (links) links->count_device_breaks();    // all ranks are here
        for (auto &h : host_fixes)
          if (h.store_local && ntimestep % h.period == 0) h.fix->post_force(vflag);
        timer->stamp(Timer::MODIFY);
        if (ntimestep == output->next) {    // dumps of those records only
          output->write(ntimestep);
          timer->stamp(Timer::OUTPUT);
        }
        continue;
      }

      // a synchronised step: the host sees the end of the step as on the CPU; where the
      // contact history is needed on the host (energies or virial tallied, end of the run) and
      // the device has its own candidates, a re-neighbouring hands them over
      timer->stamp();
      // read by local index before a re-neighbouring may reorder the DEs
      tagint who = st.tc_index >= 0 && st.tc_index < atom->nlocal ? atom->tag[st.tc_index] : 0;
      const bool handover =
          device_rebuilt && (eflag || vflag || ntimestep == update->laststep || stop);
      // without the kept forces (a timeout's step) setforce / freeze need the host's
      const bool host_eval = eflag || vflag || (raw_wanted && !raw_kept);
      DeviceDiag dd{};
      if (!host_eval) read_device_diagnostics(dd);
      if (handover) {
        reneighbor();
        timer->stamp(Timer::NEIGH);
      } else if (sync == SYNC_FULL) {
        sync_host();
      } else {
        sync_state();
      }
      // the links deleted since the last synchronised step (before the host evaluates any)
      if (links) links->count_device_breaks();
      diagnostic_pass(host_eval, dd, raw_kept);
      if (fix_dt) {
        double tc = st.tc, all;
        tagint whoall;
        MPI_Allreduce(&tc, &all, 1, MPI_DOUBLE, MPI_MIN, world);
        if (tc != all) who = 0;
        MPI_Allreduce(&who, &whoall, 1, MPI_LMP_TAGINT, MPI_MAX, world);
        fix_dt->set_critical(all, whoall);
      }
      for (auto &h : host_fixes) {
        if (ntimestep % h.period) continue;
        if (h.store_local)
          h.fix->post_force(vflag);
        else
          h.fix->end_of_step();
      }
      timer->stamp(Timer::MODIFY);
      if (ntimestep == output->next) {
        timer->stamp();
        output->write(ntimestep);
        timer->stamp(Timer::OUTPUT);
      }
      if (stop) break;
    } catch (std::runtime_error &e) {    // the engine's (LAMMPS's own errors pass through)
      error->one(FLERR, "Run style verlet/gpu: {}", e.what());
    }
  }
}

#else    // no CUDA: init() refuses the style

void VerletDEMGPU::configure_engine() {}
void VerletDEMGPU::upload_all() {}
void VerletDEMGPU::sync_host() {}
void VerletDEMGPU::sync_state() {}
void VerletDEMGPU::fetch_link_history() {}
void VerletDEMGPU::process_events() {}
void VerletDEMGPU::diagnostic_pass(bool, const DeviceDiag &, bool) {}
void VerletDEMGPU::setup(int flag) { Verlet::setup(flag); }
void VerletDEMGPU::setup_minimal(int flag) { Verlet::setup_minimal(flag); }
void VerletDEMGPU::to_device() {}
void VerletDEMGPU::reneighbor() {}
void VerletDEMGPU::exchange_ghost_kinematics() {}
void VerletDEMGPU::reverse_ghost_forces() {}
int VerletDEMGPU::sync_step(bigint) { return SYNC_FULL; }
void VerletDEMGPU::run(int n) { Verlet::run(n); }

#endif

void VerletDEMGPU::cleanup()
{
  // the run's last step was a full synchronisation: the host's rows are current
  if (links) links->set_history_fetch(nullptr);
  Verlet::cleanup();
}

double VerletDEMGPU::memory_usage()
{
#ifdef DEMC_HAVE_CUDA
  return engine ? (double) engine->memory_bytes() : 0.0;
#else
  return 0.0;
#endif
}
