// Frictional contact between non-linked DEs (doc/model.rst): no force when apart,
// compression-only linear spring K_n = E S/(Ri+Rj), Coulomb cap, viscous damper energy, shear
// energy released on separation, lever-arm torques.
#include "demc/contact.h"
#include "law_test_common.h"

#include <gtest/gtest.h>

using namespace lawtest;

namespace {

constexpr double Ri = 0.0125, Rj = 0.0075;    // Ri + Rj = 0.02 exactly representable sum
constexpr double MEFF = 0.004;                // effective mass [kg]

ContactParams contact_params()
{
  ContactParams p{};    // value-initialized: rolling off
  p.E = 31.0e9;
  p.rs = 0.5 / 1.2;
  p.tan_phi_c = 0.55;
  p.beta = 0.0;
  p.surface = SURFACE_MIN;
  return p;
}

double kn_contact(const ContactParams &p)
{
  const double r = p.surface == SURFACE_MEAN ? 0.5 * (Ri + Rj) : Rj;
  return p.E * PI * r * r / (Ri + Rj);
}

// spin drive at fixed overlap (see test_concrete_shear.cpp): shear force on j grows by
// Ks du along +y per step, F_n exactly constant
PairKin spin_drive(double D, double du, double dt)
{
  PairKin k = pair_at_rest(vec3{D, 0.0, 0.0}, Ri, Rj);
  k.wi = k.wj = vec3{0.0, 0.0, du / (D * dt)};
  return k;
}

}    // namespace

TEST(ContactLaw, NoForceWhenApart)
{
  const ContactParams p = contact_params();
  for (double gap : {0.0, 1e-9, 1e-4}) {
    ContactState s{vec3{0.0, 0.0, 0.0}};
    PairKin k = pair_at_rest(vec3{0.0, Ri + Rj + gap, 0.0}, Ri, Rj);
    k.vj = vec3{0.0, -1.0, 0.3};    // approaching and sliding: still apart this step
    k.wi = vec3{1.0, 2.0, 3.0};
    const ContactResult r = contact_step(p, k, MEFF, s, 1e-6);
    EXPECT_EQ(r.touching, 0) << "gap " << gap << " (D = Ri + Rj counts as apart)";
    EXPECT_EQ(norm(r.F), 0.0);
    EXPECT_EQ(norm(r.Ti) + norm(r.Tj), 0.0);
    EXPECT_EQ(r.Kn, 0.0);
    EXPECT_EQ(r.Ks, 0.0);
    EXPECT_EQ(r.e_el, 0.0);
    EXPECT_EQ(norm(s.Fs), 0.0);
  }
}

TEST(ContactLaw, CompressionOnlyLinearSpring)
{
  for (int mode : {SURFACE_MIN, SURFACE_MEAN}) {
    ContactParams p = contact_params();
    p.surface = mode;
    const double Kn = kn_contact(p);
    EXPECT_DOUBLE_EQ(interaction_surface(Ri, Rj, mode),
                     mode == SURFACE_MIN ? PI * Rj * Rj : PI * 0.01 * 0.01);
    const vec3 n = unit(vec3{2.0, -1.0, 2.0});
    for (double u : {1e-8, 1e-6, 1e-4}) {
      ContactState s{vec3{0.0, 0.0, 0.0}};
      const PairKin k = pair_at_rest((Ri + Rj - u) * n, Ri, Rj);
      const ContactResult r = contact_step(p, k, MEFF, s, 1e-6);
      ASSERT_EQ(r.touching, 1);
      // u is recovered from Ri + Rj - |d| to a few ulp of Ri + Rj
      const double tol = Kn * 8 * EPS * (Ri + Rj);
      EXPECT_NEAR(r.Fn, Kn * u, tol);
      EXPECT_NEAR(norm(r.F - (Kn * u) * n), 0.0, tol);
      EXPECT_GE(r.Fn, 0.0);
      EXPECT_DOUBLE_EQ(r.Kn, Kn);
      EXPECT_DOUBLE_EQ(r.Ks, p.rs * Kn);
      EXPECT_NEAR(r.e_el, 0.5 * Kn * u * u, 0.5 * Kn * u * 16 * EPS * (Ri + Rj));
    }
  }
  // a damper may not pull the spheres together: fast separation gives Fn = 0, never < 0
  ContactParams p = contact_params();
  p.beta = 0.7;
  ContactState s{vec3{0.0, 0.0, 0.0}};
  PairKin k = pair_at_rest(vec3{Ri + Rj - 1e-7, 0.0, 0.0}, Ri, Rj);
  k.vj = vec3{50.0, 0.0, 0.0};
  const ContactResult r = contact_step(p, k, MEFF, s, 1e-6);
  EXPECT_EQ(r.touching, 1);
  EXPECT_EQ(r.Fn, 0.0);
  EXPECT_GE(r.w_damp, 0.0);
}

TEST(ContactLaw, CoulombCap)
{
  const ContactParams p = contact_params();
  const double Kn = kn_contact(p);
  const double Ks = p.rs * Kn;
  const double u = 2e-6;
  const double D = Ri + Rj - u;
  const double dt = 1e-7;
  ContactState s{vec3{0.0, 0.0, 0.0}};
  const double Fc_guess = p.tan_phi_c * Kn * u;
  const double du = Fc_guess / (Ks * 300.3);
  const PairKin k = spin_drive(D, du, dt);
  int n_elastic = 0, n_slide = 0;
  for (int step = 1; step <= 600; ++step) {
    const vec3 Fs_prev = s.Fs;
    const ContactResult r = contact_step(p, k, MEFF, s, dt);
    const double Fc = p.tan_phi_c * r.Fn;
    const double trial = norm(Fs_prev) + Ks * du;
    EXPECT_LE(norm(s.Fs), Fc * (1.0 + 1e-14));
    if (trial <= Fc) {
      EXPECT_NEAR(norm(s.Fs), trial, 1e-12 * Fc);
      EXPECT_EQ(r.w_fric, 0.0);
      n_elastic++;
    } else {
      EXPECT_NEAR(norm(s.Fs), Fc, 1e-14 * Fc);
      EXPECT_GT(r.w_fric, 0.0);
      n_slide++;
    }
    EXPECT_NEAR(r.F.y, norm(s.Fs), 1e-14 * Fc) << "shear on j along the drive";
  }
  EXPECT_EQ(n_elastic, 300);
  EXPECT_EQ(n_slide, 300);
}

// The energy dissipated by a Coulomb slider in a step is the friction force times the slip:
// with the elastic predictor |Fs_trial| = |Fs_prev| + Ks du and the return to Fc, the slip is
// (|Fs_trial| - Fc)/Ks and the dissipation Fc (|Fs_trial| - Fc)/Ks (backward-Euler return
// mapping; in steady sliding this is Fc du, the work of the constant friction force, which is
// also what the drive puts in since the stored energy does not change).
// Exposes a bug: kinematics.h cap_magnitude returns 1/2 (|f|^2 - fmax^2)/k, which exceeds
// fmax (|f| - fmax)/k by 1/2 k slip^2 each sliding step (relative excess 1/2 Ks du / Fc, here
// about 1.7e-3 per step; it does not vanish when accumulated over a fixed sliding distance
// unless dt -> 0).
TEST(ContactLaw, SlidingDissipationIsFrictionForceTimesSlip)
{
  const ContactParams p = contact_params();
  const double Kn = kn_contact(p);
  const double Ks = p.rs * Kn;
  const double u = 2e-6;
  const double dt = 1e-7;
  ContactState s{vec3{0.0, 0.0, 0.0}};
  const double du = p.tan_phi_c * Kn * u / (Ks * 300.3);
  const PairKin k = spin_drive(Ri + Rj - u, du, dt);
  double w_sum = 0.0, w_exp_sum = 0.0;
  for (int step = 1; step <= 1000; ++step) {
    const vec3 Fs_prev = s.Fs;
    const ContactResult r = contact_step(p, k, MEFF, s, dt);
    const double Fc = p.tan_phi_c * r.Fn;
    const double trial = norm(Fs_prev) + Ks * du;
    const double w_exp = trial > Fc ? Fc * (trial - Fc) / Ks : 0.0;
    w_sum += r.w_fric;
    w_exp_sum += w_exp;
    if (step > 400) {
      EXPECT_NEAR(w_exp, Fc * du, 1e-9 * Fc * du) << "steady sliding";
    }
  }
  // 1e-9: the per-step values are products of a few rounded terms
  EXPECT_NEAR(w_sum, w_exp_sum, 1e-9 * w_exp_sum);
}

// Viscous normal damper c = 2 beta sqrt(meff Kn): its dissipation is never negative, and equals
// c vn^2 dt when the damped force stays compressive.
TEST(ContactLaw, DampingEnergyNonNegative)
{
  ContactParams p = contact_params();
  p.beta = 0.3;
  const double Kn = kn_contact(p);
  const double c = 2.0 * p.beta * std::sqrt(MEFF * Kn);
  const double dt = 1e-7;
  int n_clipped = 0, n_free = 0;
  for (double u : {1e-8, 1e-6, 1e-5}) {
    for (double vn = -20.0; vn <= 20.0; vn += 0.37) {
      ContactState s{vec3{0.0, 0.0, 0.0}};
      PairKin k = pair_at_rest(vec3{0.0, 0.0, Ri + Rj - u}, Ri, Rj);
      k.vj = vec3{0.0, 0.0, vn};    // vn > 0: separating
      const ContactResult r = contact_step(p, k, MEFF, s, dt);
      ASSERT_EQ(r.touching, 1);
      EXPECT_GE(r.w_damp, 0.0) << "u " << u << " vn " << vn;
      EXPECT_GE(r.Fn, 0.0);
      const double fel = Kn * (Ri + Rj - norm(k.d));
      if (fel - c * vn > 0.0) {
        EXPECT_NEAR(r.Fn, fel - c * vn, 1e-12 * (fel + c * std::fabs(vn)));
        EXPECT_NEAR(r.w_damp, c * vn * vn * dt, 1e-12 * c * vn * vn * dt + 1e-300);
        n_free++;
      } else {
        EXPECT_EQ(r.Fn, 0.0);
        EXPECT_LE(r.w_damp, c * vn * vn * dt * (1.0 + 1e-12));
        n_clipped++;
      }
    }
  }
  EXPECT_GT(n_free, 50);
  EXPECT_GT(n_clipped, 50);
}

TEST(ContactLaw, ShearEnergyReleasedOnSeparation)
{
  const ContactParams p = contact_params();
  const double Kn = kn_contact(p);
  const double Ks = p.rs * Kn;
  const double u = 2e-6, dt = 1e-7;
  ContactState s{vec3{0.0, 0.0, 0.0}};
  const double du = p.tan_phi_c * Kn * u / (Ks * 100.3);
  const PairKin k = spin_drive(Ri + Rj - u, du, dt);
  ContactResult r;
  for (int step = 0; step < 50; ++step) r = contact_step(p, k, MEFF, s, dt);    // elastic
  const vec3 Fs = s.Fs;
  ASSERT_GT(norm(Fs), 0.0);
  EXPECT_NEAR(r.e_el, 0.5 * Kn * u * u + 0.5 * dot(Fs, Fs) / Ks, 1e-9 * r.e_el);
  PairKin k2 = pair_at_rest(vec3{Ri + Rj + 1e-7, 0.0, 0.0}, Ri, Rj);
  r = contact_step(p, k2, MEFF, s, dt);
  EXPECT_EQ(r.touching, 0);
  EXPECT_NEAR(r.w_fric, 0.5 * dot(Fs, Fs) / Ks, 1e-14 * 0.5 * dot(Fs, Fs) / Ks);
  EXPECT_EQ(norm(s.Fs), 0.0) << "history cleared";
  // a second step apart releases nothing more
  r = contact_step(p, k2, MEFF, s, dt);
  EXPECT_EQ(r.w_fric, 0.0);
}

TEST(ContactLaw, LeverArmTorquesConserveAngularMomentum)
{
  const ContactParams p = contact_params();
  ContactState s{vec3{0.0, 0.0, 0.0}};
  PairKin k = pair_at_rest((Ri + Rj - 3e-6) * unit(vec3{0.4, 0.5, -0.2}), Ri, Rj);
  k.vj = vec3{1e-2, -3e-2, 2e-2};
  k.wi = vec3{1.0, 0.0, -2.0};
  k.wj = vec3{0.5, 3.0, 1.0};
  const ContactResult r = contact_step(p, k, MEFF, s, 1e-6);
  ASSERT_EQ(r.touching, 1);
  const vec3 Fs = r.F - r.Fn * r.n;
  ASSERT_GT(norm(Fs), 0.0);
  EXPECT_NEAR(norm(r.Ti + r.li * cross(r.n, Fs)), 0.0, 1e-12 * r.li * norm(Fs));
  EXPECT_NEAR(norm(r.Tj + r.lj * cross(r.n, Fs)), 0.0, 1e-12 * r.lj * norm(Fs));
  EXPECT_NEAR(norm(cross(k.d, r.F) + r.Ti + r.Tj), 0.0, 1e-12 * norm(k.d) * norm(r.F));
}

// Rolling resistance (pair_coeff ... rolling): the links' moment transfer law with the contact's
// normal force. Pure rolling without slip at fixed overlap (w_i = -Rj a e, w_j = Ri a e: the
// contact point does not slide, see test_mtl.cpp): the rolling moment grows by k_r dtheta per step,
// k_r = beta_r Ks Ri Rj, until it is capped at eta_r min(R) Fn; the cap dissipates M_cap times
// the plastic rotation; the torques on i and j are opposite; separation releases the spring energy.
TEST(ContactLaw, RollingResistanceElasticThenCapped)
{
  ContactParams p = contact_params();
  p.rolling = 1;
  p.roll = MomentLaw{0.6, 0.4, 0.3, 0.2};
  const double Kn = kn_contact(p);
  const double Ks = p.rs * Kn;
  const double kr = p.roll.beta_r * Ks * Ri * Rj;
  const double u = 2e-6, dt = 1e-7;
  const double D = Ri + Rj - u;
  const double Mcap = p.roll.eta_r * Rj * Kn * u;
  const double dth = Mcap / (kr * 200.3);
  PairKin k = pair_at_rest(vec3{D, 0.0, 0.0}, Ri, Rj);
  const double a = dth / dt / (Ri + Rj);
  k.wi = (-Rj * a) * vec3{0.0, 0.0, 1.0};
  k.wj = (Ri * a) * vec3{0.0, 0.0, 1.0};
  ContactState s{};
  int n_elastic = 0, n_capped = 0;
  for (int step = 1; step <= 400; ++step) {
    const double m_prev = norm(s.Mr);
    const ContactResult r = contact_step(p, k, MEFF, s, dt);
    ASSERT_EQ(r.touching, 1);
    EXPECT_NEAR(norm(s.Fs), 0.0, 1e-9 * Mcap / Rj) << "no slip at the contact point";
    const double trial = m_prev + kr * dth;
    if (trial <= Mcap) {
      EXPECT_NEAR(norm(s.Mr), trial, 1e-9 * Mcap);
      EXPECT_EQ(r.w_fric, 0.0);
      n_elastic++;
    } else {
      EXPECT_NEAR(norm(s.Mr), Mcap, 1e-12 * Mcap);
      EXPECT_NEAR(r.w_fric, Mcap * (trial - Mcap) / kr, 1e-6 * Mcap * (trial - Mcap) / kr);
      n_capped++;
    }
    EXPECT_LT(s.Mr.z, 0.0) << "the moment on j resists its spin";
    EXPECT_NEAR(norm(r.Ti + r.Tj), 0.0, 1e-12 * Mcap) << "a pure moment pair";
    EXPECT_DOUBLE_EQ(r.Kr, kr);
    EXPECT_DOUBLE_EQ(r.Ktw, p.roll.beta_tw * Ks * Ri * Rj);
  }
  EXPECT_EQ(n_elastic, 200);
  EXPECT_EQ(n_capped, 200);
  const double stored = 0.5 * dot(s.Mr, s.Mr) / kr;
  const ContactResult r = contact_step(p, pair_at_rest(vec3{Ri + Rj + 1e-7, 0.0, 0.0}, Ri, Rj), MEFF, s, dt);
  EXPECT_EQ(r.touching, 0);
  EXPECT_NEAR(r.w_fric, stored, 1e-12 * stored) << "the rolling spring's energy is released";
  EXPECT_EQ(norm(s.Mr), 0.0);
  // without rolling the same drive gives no moment at all
  ContactParams off = contact_params();
  ContactState s2{};
  const ContactResult r2 = contact_step(off, k, MEFF, s2, dt);
  // (the lever-arm torques of the rounding-level shear force aside)
  EXPECT_LT(norm(r2.Ti + r2.Tj), 1e-9 * Mcap);
  EXPECT_EQ(r2.Kr, 0.0);
}
