// Frictional contact between DEs that touch and are not linked (doc/model.rst):
// compression-only linear spring with K_n = E_mu S / (Ri + Rj), incremental objective shear with
// Coulomb friction tan(phi_c), optional viscous normal damping c_n = 2 beta sqrt(m_eff K_n) and an
// optional rolling and twisting resistance (the moment transfer law of the links, with the
// contact's normal force: demc/moment_transfer.h).
#ifndef DEMC_CONTACT_H
#define DEMC_CONTACT_H

#include "demc/kinematics.h"
#include "demc/moment_transfer.h"

namespace demc {

enum SurfaceMode { SURFACE_MIN = 0, SURFACE_MEAN = 1 };

// pi min(Ri,Rj)^2 (SDEC/YADE convention, default) or pi ((Ri+Rj)/2)^2
DEMC_HD double interaction_surface(double Ri, double Rj, int mode)
{
  double r = mode == SURFACE_MEAN ? 0.5 * (Ri + Rj) : dmin(Ri, Rj);
  return PI * r * r;
}

struct ContactParams {
  double E;          // micro Young modulus [Pa]
  double rs;         // K_s / K_n
  double tan_phi_c;  // contact friction
  double beta;       // viscous damping ratio of the normal spring (0: none)
  int surface;       // SurfaceMode
  int rolling;       // 1: rolling and twisting resistance with the law 'roll'
  MomentLaw roll;    // beta_r, eta_r, beta_tw, eta_tw (rolling only)
};

struct ContactState {
  vec3 Fs;           // shear force on j [N]
  vec3 Mr;           // rolling moment on j [N m] (rolling only)
  double Mt;         // twisting moment on j about n [N m] (rolling only)
};
constexpr int CONTACT_STATE_SIZE = 7;
// the history a contact keeps when no pair of types rolls: the shear force only
constexpr int CONTACT_SHEAR_STATE_SIZE = 3;

struct ContactResult {
  vec3 F, Ti, Tj;    // force on j, torques on i and j
  double Kn, Ks;     // stiffnesses for the critical time step (0 when not touching)
  double Kr, Ktw;    // rotational stiffnesses of the rolling resistance (0 without)
  double li, lj;
  vec3 n;
  double Fn;         // normal force (>= 0)
  double e_el;       // elastic energy stored after the step
  double w_fric;     // dissipated by sliding this step
  double w_damp;     // dissipated by the viscous normal damper this step
  int touching;      // 0: the spheres are apart, history must be cleared
};

DEMC_HD ContactResult contact_step(const ContactParams &p, const PairKin &k, double meff,
                                   ContactState &s, double dt)
{
  const PairGeom g = pair_geometry(k);
  ContactResult r;
  r.n = g.n;
  r.li = g.li;
  r.lj = g.lj;
  r.w_fric = 0.0;
  r.w_damp = 0.0;
  r.Kr = r.Ktw = 0.0;
  const double Rsum = k.Ri + k.Rj;
  const double S = interaction_surface(k.Ri, k.Rj, p.surface);
  const double Kn = p.E * S / Rsum;
  const double Ks = p.rs * Kn;
  const double u = Rsum - g.D;
  if (u <= 0.0) {
    // apart: no tension; shear energy left in the spring is released by the separation
    r.w_fric = spring_energy(s.Fs, Ks);
    s.Fs = vec3{0.0, 0.0, 0.0};
    if (p.rolling) {
      r.w_fric += moment_energy(p.roll, Ks, k, s.Mr, s.Mt);
      s.Mr = vec3{0.0, 0.0, 0.0};
      s.Mt = 0.0;
    }
    set_no_force(r);
    r.Kn = r.Ks = 0.0;
    r.touching = 0;
    return r;
  }
  r.touching = 1;
  r.Kn = Kn;
  r.Ks = Ks;
  const double fel = Kn * u;
  double fn = fel;
  if (p.beta > 0.0) {
    fn = fel - 2.0 * p.beta * sqrt(meff * Kn) * g.vn;
    if (fn < 0.0) fn = 0.0;    // a damper may not pull the spheres together
    r.w_damp = -(fn - fel) * g.vn * dt;
  }
  const double twist = 0.5 * dt * dot(g.n, k.wi + k.wj);
  vec3 Fs = dt > 0.0 ? rotate_tangential(s.Fs, g.n, twist) - (Ks * dt) * g.vt : s.Fs;
  r.w_fric = cap_magnitude(Fs, fn * p.tan_phi_c, Ks);
  s.Fs = Fs;
  set_pair_forces(r, g, fn, Fs, false);
  r.e_el = 0.5 * Kn * u * u + spring_energy(Fs, Ks);
  if (p.rolling) {
    const MomentStep m = moment_transfer(p.roll, Ks, k, g, fn, twist, dt, s.Mr, s.Mt, r.w_fric);
    r.Tj = r.Tj + m.M;
    r.Ti = r.Ti - m.M;
    r.Kr = m.Kr;
    r.Ktw = m.Ktw;
    r.e_el += m.e_el;
  }
  return r;
}

}    // namespace demc
#endif
