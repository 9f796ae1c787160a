// Moment transfer law (doc/model.rst): rolling and twisting springs between two DEs,
// elastic-perfectly plastic, k_r = beta_r K_s Ri Rj with |M_r| <= eta_r min(Ri, Rj) |F_n|, and the
// same for twisting about the normal with beta_tw, eta_tw. One rule for the concrete links
// (rotation mtl) and the frictional contacts (rolling), on the CPU and in the kernels.
#ifndef DEMC_MOMENT_TRANSFER_H
#define DEMC_MOMENT_TRANSFER_H

#include "demc/kinematics.h"

namespace demc {

struct MomentLaw {
  double beta_r, eta_r, beta_tw, eta_tw;
};

struct MomentStep {
  vec3 M;            // moment on j (on i: -M) [N m]
  double Kr, Ktw;    // rotational stiffnesses for the critical time step
  double e_el;       // elastic energy of the two springs after the step [J]
};

// Rolling and twisting stiffnesses k_r = beta_r Ks Ri Rj, k_tw = beta_tw Ks Ri Rj
DEMC_HD void moment_stiffness(const MomentLaw &m, double Ks, const PairKin &k, double &kr, double &ktw)
{
  kr = m.beta_r * Ks * k.Ri * k.Rj;
  ktw = m.beta_tw * Ks * k.Ri * k.Rj;
}

// Elastic energy of the two springs holding the moments Mr and Mt
DEMC_HD double moment_spring_energy(double kr, double ktw, vec3 Mr, double Mt)
{
  return spring_energy(Mr, kr) + (ktw > 0.0 ? 0.5 * Mt * Mt / ktw : 0.0);
}

// Advances the stored rolling moment Mr (tangential, objective: turned with the pair's spin
// 'twist' like the shear force) and twisting moment Mt by the relative spin over dt, caps them at
// their plastic limits for the normal force magnitude afn, and adds the energy the caps
// dissipate to w. dt = 0 keeps the stored moments (the forces of the stored state).
DEMC_HD MomentStep moment_transfer(const MomentLaw &m, double Ks, const PairKin &k,
                                   const PairGeom &g, double afn, double twist, double dt,
                                   vec3 &Mr, double &Mt, double &w)
{
  MomentStep r;
  double kr, ktw;
  moment_stiffness(m, Ks, k, kr, ktw);
  const double rmin = dmin(k.Ri, k.Rj);
  vec3 mr = dt > 0.0 ? rotate_tangential(Mr, g.n, twist) - (kr * dt) * tangential_part(g.wrel, g.n)
                     : Mr;
  w += cap_magnitude(mr, m.eta_r * rmin * afn, kr);
  double mt = Mt - ktw * dt * dot(g.wrel, g.n);
  const double mt_max = m.eta_tw * rmin * afn;
  if (mt > mt_max || mt < -mt_max) {
    const double mc = mt > 0.0 ? mt_max : -mt_max;
    if (ktw > 0.0) w += mt_max * (fabs(mt) - mt_max) / ktw;
    mt = mc;
  }
  Mr = mr;
  Mt = mt;
  r.M = mr + mt * g.n;
  r.Kr = kr;
  r.Ktw = ktw;
  r.e_el = moment_spring_energy(kr, ktw, mr, mt);
  return r;
}

// Elastic energy the two springs hold (released when the pair separates)
DEMC_HD double moment_energy(const MomentLaw &m, double Ks, const PairKin &k, vec3 Mr, double Mt)
{
  double kr, ktw;
  moment_stiffness(m, Ks, k, kr, ktw);
  return moment_spring_energy(kr, ktw, Mr, Mt);
}

}    // namespace demc
#endif
