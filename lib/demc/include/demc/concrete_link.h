// Cohesive concrete link (doc/model.rst): linear elastic compression, tension with
// linear or bilinear softening and damage-secant unloading, incremental objective shear with a modified
// Mohr-Coulomb strength, tension and shear breakage, a compression-only frictional remnant after
// breakage, and an optional moment transfer law. Written once for the CPU styles and the CUDA
// kernels; sign convention: compression positive, forces are those exerted on j by i.
#ifndef DEMC_CONCRETE_LINK_H
#define DEMC_CONCRETE_LINK_H

#include "demc/kinematics.h"
#include "demc/moment_transfer.h"

namespace demc {

enum RotationMode { ROT_FREE = 0, ROT_BLOCKED = 1, ROT_MTL = 2 };
// what a broken link leaves behind (doc/model.rst)
enum RemnantMode { REMNANT_NONE = 0, REMNANT_SHEAR = 1, REMNANT_ALL = 2 };
enum LinkStatus { LINK_INTACT = 0, LINK_REMNANT = 1 };

struct ConcreteParams {
  double E;           // micro Young modulus E_mu [Pa]
  double rs;          // K_s / K_n [-]
  double T;           // local tensile strength [Pa]
  double C0;          // local cohesion [Pa]
  double tan_phi_i;   // internal friction of intact links
  double tan_phi_c;   // friction of remnants
  double zeta;        // softening factor: fracture work = (1 + zeta) x elastic energy at the limit
  // softening shape (doc/model.rst): linear (soft_rho <= 1, zero included; rupture opening (1 + zeta)
  // x the elastic limit opening) or bilinear: the force falls from Ft to soft_psi Ft over the
  // first u1 of opening past the elastic limit, then to zero at soft_rho u1
  double soft_psi;
  double soft_rho;
  int remnant;        // RemnantMode
  double remnant_open;// REMNANT_ALL: remnant removed once D > remnant_open * D0
  int coupling;       // 1: cohesion decreases with tensile damage, C = C0 (1 - d)
  int rotation;       // RotationMode
  double beta_r, eta_r, beta_tw, eta_tw;  // MTL: k_r = beta_r Ks Ri Rj, |M_r| <= eta_r min(R) |Fn|
  // strain-rate dependence of the tensile strength and of the fracture energy; off: rate 0
  int rate;           // 1: T_d = T DIF_s(filtered local tensile strain rate), G_d = G DIF_G
  double rate_delta;  // exponent of the DIF_s law below rate_switch (Malvar-Ross: 1/(1+8 f_c/10 MPa))
  double rate_beta;   // factor of the DIF_s law above rate_switch, beta (rate/1e-6)^(1/3)
  double rate_switch; // strain rate where the DIF_s law turns to slope 1/3 [1/s] (MR 1, MC2010 10)
  double rate_tau;    // time constant of the strain-rate filter [s]
  double dif_max;     // cap of DIF_s
  double rate_energy; // exponent m of the fracture-energy factor DIF_G = DIF_s^m (0 <= m <= 2)
};

// Default exponent m of DIF_G = DIF_s^m: the spalling and notched-beam data compared in
// doc/rate_effects.rst rise the fracture energy about as the square root of the strength factor
constexpr double RATE_ENERGY_DEFAULT = 0.5;

// the link's moment transfer law (rotation mtl)
DEMC_HD MomentLaw mtl_law(const ConcreteParams &p)
{
  return MomentLaw{p.beta_r, p.eta_r, p.beta_tw, p.eta_tw};
}

// Per-link state, stored as bond history; field 0 must be D0 (BondBPM convention).
struct LinkState {
  double D0;      // reference distance [m]
  double S;       // interaction surface [m^2]
  double dmax;    // largest opening D - D0 reached [m]
  double status;  // LinkStatus
  vec3 Fs;        // shear force on j [N]
  vec3 Mr;        // rolling moment on j (MTL) [N m]
  double Mt;      // twisting moment on j about n (MTL) [N m]
  double rate;    // filtered tensile strain rate of the link [1/s] (rate dependence only)
  double dif;     // dynamic increase factor of T in force (1 without rate dependence)
};
constexpr int LINK_STATE_SIZE = 13;

struct LinkResult {
  vec3 F;             // force on j (on i: -F)
  vec3 Ti, Tj;        // torques on i and j
  double Kn, Ks;      // stiffnesses for the critical time step (initial K_n also when softening)
  double Kr, Ktw;     // MTL rotational stiffnesses
  double li, lj;      // lever arms
  vec3 n;             // unit normal i -> j
  double Fn;          // normal force, compression positive
  double delta;       // opening D - D0
  double damage;      // 1 - K_secant / K_n, 1 for remnants
  double e_el;        // elastic energy stored after the step [J]
  double w_frac;      // energy dissipated this step by softening and breakage [J]
  double w_fric;      // energy dissipated this step by friction and plastic moments [J]
  int event;          // LinkEvent of this step
  int removed;        // 1: the pair no longer interacts, the link must be deleted
};

DEMC_HD double link_kn(const ConcreteParams &p, double S, double D0) { return p.E * S / D0; }

// Strength DIF at strain rate r [1/s]: (r/r0)^delta up to rate_switch, beta (r/r0)^(1/3) above,
// r0 = 1e-6/s (Malvar & Ross 1998: delta = 1/(1 + 8 f_c/10 MPa), log beta = 6 delta - 2, switch
// 1/s; fib Model Code 2010 5.1.11.2: delta 0.018, beta 0.0062, switch 10/s), capped at dif_max;
// 1 at and below r0
DEMC_HD double tensile_dif(const ConcreteParams &p, double r)
{
  const double rs = 1.0e-6;
  if (!(r > rs)) return 1.0;
  const double d = r <= p.rate_switch ? det_pow(r / rs, p.rate_delta)
                                      : p.rate_beta * det_pow(r / rs, 1.0 / 3.0);
  return d < p.dif_max ? d : p.dif_max;
}

// Fracture-energy DIF of a link whose strength DIF is dif: DIF_G = dif^m (m = rate_energy)
DEMC_HD double energy_dif(const ConcreteParams &p, double dif)
{
  if (p.rate_energy == 1.0) return dif;
  if (p.rate_energy == 2.0) return dif * dif;
  return det_pow(dif, p.rate_energy);    // 1 for dif 1 or m 0
}

// Softening factor of a link at strength DIF dif: the rupture opening (1 + zeta_d) dif T D0/E_mu
// is chosen so that the link's fracture work 0.5 dif T S (1 + zeta_d) dif T D0/E_mu is DIF_G
// times the static 0.5 T S (1 + zeta) T D0/E_mu: 1 + zeta_d = (1 + zeta) DIF_G / dif^2.
// zeta_d >= 0 needs dif <= (1 + zeta)^(1/(2-m)), which bond_coeff checks against dif_max.
DEMC_HD double dynamic_zeta(const ConcreteParams &p, double dif)
{
  if (dif == 1.0 || p.rate_energy == 2.0) return p.zeta;    // m = 2: the static zeta
  const double z = (1.0 + p.zeta) * energy_dif(p, dif) / (dif * dif) - 1.0;
  return z > 0.0 ? z : 0.0;
}

// The rate dependence's state update, before the step's tensile law: the filtered strain rate,
// and the DIF, which follows it only while the link is elastic; it never drops below what keeps
// the largest opening reached elastic, so a softening link's envelope (and the energy booked
// from it) never changes
DEMC_HD void update_link_rate(const ConcreteParams &p, LinkState &s, double vn, double dt)
{
  const double a = dt / (p.rate_tau + dt);    // first-order filter, stable for any dt
  s.rate += a * (vn / s.D0 - s.rate);
  const double dif_el = s.dmax * p.E / (p.T * s.D0);    // DIF at which dmax is the elastic limit
  if (dif_el > s.dif) return;                           // softening: frozen
  const double d = tensile_dif(p, s.rate);
  const double keep = dif_el * (1.0 + 1e-12);    // dmax strictly elastic despite rounding
  s.dif = d > keep ? d : keep;
}

// Opening past the elastic limit del_el at the kink of the bilinear softening: its envelope's
// softening area 0.5 Ft u1 (1 + psi rho) equals the linear one's 0.5 Ft del_el zeta, so zeta
// sets the link's fracture work for either shape
DEMC_HD double softening_kink(double del_el, double zeta, double psi, double rho)
{
  return zeta * del_el / (1.0 + psi * rho);
}

// Opening at which the link breaks in tension: (1 + zeta) del_el (linear), del_el + rho u1
DEMC_HD double rupture_opening(double del_el, double zeta, double psi = 0.0, double rho = 1.0)
{
  if (!(rho > 1.0)) return del_el * (1.0 + zeta);
  return del_el + rho * softening_kink(del_el, zeta, psi, rho);
}

// Tensile force magnitude on the softening envelope at opening delta (>= 0).
DEMC_HD double tension_envelope(double Kn, double Ft, double zeta, double delta, double psi = 0.0,
                                double rho = 1.0)
{
  double del_el = Ft / Kn;
  if (delta <= del_el) return Kn * delta;
  if (zeta <= 0.0) return 0.0;
  if (!(rho > 1.0)) {
    double f = Ft - (Kn / zeta) * (delta - del_el);
    return f > 0.0 ? f : 0.0;
  }
  const double u1 = softening_kink(del_el, zeta, psi, rho), u = delta - del_el;
  if (u <= u1) return Ft * (1.0 - (1.0 - psi) * u / u1);
  const double f = psi * Ft * (rho * u1 - u) / ((rho - 1.0) * u1);
  return f > 0.0 ? f : 0.0;
}

// The link's fracture work, the area under its whole envelope: 0.5 Ft del_el (1 + zeta) for
// either shape (for the linear one written 0.5 Ft del_r, del_r its rupture opening)
DEMC_HD double envelope_work(double Ft, double del_el, double del_r, double zeta, double rho)
{
  return !(rho > 1.0) ? 0.5 * Ft * del_r : 0.5 * Ft * del_el * (1.0 + zeta);
}

// Energy dissipated by the normal law once the opening history reached dm (exact for the
// softening envelope with secant unloading): area under the envelope up to dm minus the
// energy the secant spring still stores at dm.
DEMC_HD double softening_dissipation(double Kn, double Ft, double zeta, double dm,
                                     double psi = 0.0, double rho = 1.0)
{
  double del_el = Ft / Kn;
  if (dm <= del_el) return 0.0;
  double fe = tension_envelope(Kn, Ft, zeta, dm, psi, rho);
  const double del_r = rupture_opening(del_el, zeta, psi, rho);
  if (dm >= del_r) return envelope_work(Ft, del_el, del_r, zeta, rho);
  // area under the envelope: the elastic triangle, then a trapezoid on each branch passed
  const double u = dm - del_el;
  const double u1 = rho > 1.0 ? softening_kink(del_el, zeta, psi, rho) : u;
  const double area = u <= u1 ? 0.5 * Ft * del_el + 0.5 * u * (Ft + fe)
                              : 0.5 * Ft * del_el + 0.5 * u1 * Ft * (1.0 + psi) +
                                    0.5 * (u - u1) * (psi * Ft + fe);
  return area - 0.5 * fe * dm;
}

// Fracture energy of one link: 0.5 T^2/E_mu (1 + zeta) S D0.
DEMC_HD double link_fracture_energy(const ConcreteParams &p, double S, double D0)
{
  double Kn = link_kn(p, S, D0);
  double Ft = p.T * S;
  return 0.5 * Ft * (Ft / Kn) * (1.0 + p.zeta);
}

// LinkClass: a remnant, softening once the opening passed the elastic limit T D0 / E_mu, intact
DEMC_HD int concrete_link_class(const ConcreteParams &p, const LinkState &s)
{
  if (s.status == LINK_REMNANT) return CLASS_REMNANT;
  return s.dmax > p.T * s.dif / p.E * s.D0 ? CLASS_SOFTENING : CLASS_INTACT;
}

DEMC_HD void link_init(LinkState &s, double D0, double S)
{
  s.D0 = D0;
  s.S = S;
  s.dmax = 0.0;
  s.status = LINK_INTACT;
  s.Fs = vec3{0.0, 0.0, 0.0};
  s.Mr = vec3{0.0, 0.0, 0.0};
  s.Mt = 0.0;
  s.rate = 0.0;
  s.dif = 1.0;
}

// One time step of a concrete link: updates the state and returns forces, torques, stiffnesses,
// energies and the event. dt is the current time step.
DEMC_HD LinkResult concrete_link_step(const ConcreteParams &p, PairKin k, LinkState &s, double dt)
{
  if (p.rotation == ROT_BLOCKED) {
    // rotations blocked (Hentz thesis): no spin enters the kinematics, no torque is applied
    k.wi = vec3{0.0, 0.0, 0.0};
    k.wj = vec3{0.0, 0.0, 0.0};
  }
  const PairGeom g = pair_geometry(k);
  LinkResult r;
  r.n = g.n;
  r.li = g.li;
  r.lj = g.lj;
  r.event = EV_NONE;
  r.removed = 0;
  r.w_frac = 0.0;
  r.w_fric = 0.0;
  r.Kr = 0.0;
  r.Ktw = 0.0;

  const double Kn = link_kn(p, s.S, s.D0);
  const double Ks = p.rs * Kn;
  const double delta = g.D - s.D0;
  r.Kn = Kn;
  r.Ks = Ks;
  r.delta = delta;

  // objective carry-over of the shear force, then the elastic trial increment; dt = 0 rebuilds
  // the forces of the stored state exactly (setup of a continued or restarted run)
  const double twist = 0.5 * dt * dot(g.n, k.wi + k.wj);
  vec3 Fs = dt > 0.0 ? rotate_tangential(s.Fs, g.n, twist) - (Ks * dt) * g.vt : s.Fs;
  double Fn = 0.0;
  double e_norm = 0.0;    // elastic energy of the normal spring after the step

  if (s.status == LINK_INTACT) {
    if (p.rate && dt > 0.0) update_link_rate(p, s, g.vn, dt);
    const double Ft = p.T * s.dif * s.S;
    const double zeta = p.rate ? dynamic_zeta(p, s.dif) : p.zeta;
    const double del_el = Ft / Kn;
    const double psi = p.soft_psi, rho = p.soft_rho;
    const double del_r = rupture_opening(del_el, zeta, psi, rho);
    // the softening bookkeeping only matters once the elastic limit has been passed
    const double w_before =
        s.dmax > del_el ? softening_dissipation(Kn, Ft, zeta, s.dmax, psi, rho) : 0.0;
    double dm = s.dmax;
    if (delta > dm) dm = delta;

    if (delta > del_r) {
      // tensile rupture: everything not yet dissipated of the link's fracture energy goes now,
      // together with the shear (and moment) energy it still held
      r.event = EV_BREAK_TENSION;
      r.w_frac = envelope_work(Ft, del_el, del_r, zeta, rho) - w_before + spring_energy(s.Fs, Ks);
      if (p.rotation == ROT_MTL) r.w_frac += moment_energy(mtl_law(p), Ks, k, s.Mr, s.Mt);
      s.dmax = dm;
      s.Fs = vec3{0.0, 0.0, 0.0};
      s.Mr = vec3{0.0, 0.0, 0.0};
      s.Mt = 0.0;
      if (p.remnant == REMNANT_ALL) {
        s.status = LINK_REMNANT;    // crack-closure memory at D0
      } else {
        r.removed = 1;
      }
      set_no_force(r);
      r.damage = 1.0;
      if (r.removed) r.Kn = r.Ks = 0.0;
      return r;
    }

    // normal force: full stiffness in compression (unilateral crack closure), secant in tension
    double Ksec = Kn;
    if (dm > del_el) Ksec = tension_envelope(Kn, Ft, zeta, dm, psi, rho) / dm;
    if (delta <= 0.0) {
      Fn = -Kn * delta;
      e_norm = 0.5 * Kn * delta * delta;
    } else {
      Fn = -Ksec * delta;
      e_norm = 0.5 * Ksec * delta * delta;
    }
    r.w_frac = dm > del_el ? softening_dissipation(Kn, Ft, zeta, dm, psi, rho) - w_before : 0.0;
    s.dmax = dm;
    const double damage = 1.0 - Ksec / Kn;
    r.damage = damage;

    // modified Mohr-Coulomb strength with the current (possibly softened) normal force
    const double C = p.coupling ? p.C0 * (1.0 - damage) : p.C0;
    const double fs_max = C * s.S + Fn * p.tan_phi_i;
    if (dot(Fs, Fs) > (fs_max > 0.0 ? fs_max * fs_max : 0.0)) {
      r.event = EV_BREAK_SHEAR;
      r.damage = 1.0;
      const double w_mom = p.rotation == ROT_MTL ? moment_energy(mtl_law(p), Ks, k, s.Mr, s.Mt) : 0.0;
      s.Mr = vec3{0.0, 0.0, 0.0};
      s.Mt = 0.0;
      if (Fn > 0.0 && p.remnant != REMNANT_NONE) {
        // cohesion lost: the pair goes on as a compression-only frictional remnant at D0
        s.status = LINK_REMNANT;
        double e_trial = spring_energy(Fs, Ks);
        cap_magnitude(Fs, Fn * p.tan_phi_c, Ks);
        r.w_frac += e_trial - spring_energy(Fs, Ks) + w_mom;
        s.Fs = Fs;
        set_pair_forces(r, g, Fn, Fs, p.rotation == ROT_BLOCKED);
        r.e_el = e_norm + spring_energy(Fs, Ks);
        return r;
      }
      // broken in tension (or no remnant wanted): normal force set to zero, the pair is dropped
      r.w_frac += e_norm + spring_energy(Fs, Ks) + w_mom;
      r.removed = 1;
      s.Fs = vec3{0.0, 0.0, 0.0};
      set_no_force(r);
      r.Kn = r.Ks = 0.0;
      return r;
    }
    s.Fs = Fs;
    set_pair_forces(r, g, Fn, Fs, p.rotation == ROT_BLOCKED);
    r.e_el = e_norm + spring_energy(Fs, Ks);

    if (p.rotation == ROT_MTL) {
      // rolling and twisting springs, elastic-perfectly plastic (demc/moment_transfer.h)
      const MomentStep m = moment_transfer(mtl_law(p), Ks, k, g, Fn > 0.0 ? Fn : -Fn, twist, dt,
                                           s.Mr, s.Mt, r.w_fric);
      r.Tj = r.Tj + m.M;
      r.Ti = r.Ti - m.M;
      r.Kr = m.Kr;
      r.Ktw = m.Ktw;
      r.e_el += m.e_el;
    }
    return r;
  }

  // frictional remnant of a broken link: compression-only at D0, Coulomb friction phi_c
  r.damage = 1.0;
  const double open_limit = p.remnant == REMNANT_ALL ? (p.remnant_open - 1.0) * s.D0 : 0.0;
  if (delta >= open_limit && (p.remnant != REMNANT_ALL || delta > open_limit)) {
    r.event = EV_REMNANT_SEPARATED;
    r.removed = 1;
    r.w_fric = spring_energy(s.Fs, Ks);
    s.Fs = vec3{0.0, 0.0, 0.0};
    set_no_force(r);
    r.Kn = r.Ks = 0.0;
    return r;
  }
  if (delta >= 0.0) {
    // open crack kept in memory (REMNANT_ALL): no force until it closes again
    r.w_fric = spring_energy(s.Fs, Ks);
    s.Fs = vec3{0.0, 0.0, 0.0};
    set_no_force(r);
    return r;
  }
  Fn = -Kn * delta;
  r.w_fric = cap_magnitude(Fs, Fn * p.tan_phi_c, Ks);
  s.Fs = Fs;
  set_pair_forces(r, g, Fn, Fs, p.rotation == ROT_BLOCKED);
  r.e_el = 0.5 * Kn * delta * delta + spring_energy(Fs, Ks);
  return r;
}

}    // namespace demc
#endif
