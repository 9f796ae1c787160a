// Concrete link with bilinear tensile softening (doc/model.rst): the envelope against its
// analytic shape, the dissipation against a numerical integration of that shape, a pull to
// rupture whose dissipation sums to the link's fracture energy, and secant unloading from the
// tail.
#include "law_test_common.h"

#include <gtest/gtest.h>

using namespace lawtest;

namespace {

// fib Model Code 2010's crack-opening law: 0.2 f_t at the kink, rupture at 5 times its opening
constexpr double PSI = 0.2, RHO = 5.0;

ConcreteParams bilinear_params()
{
  ConcreteParams p = concrete_params();    // zeta = 4
  p.soft_psi = PSI;
  p.soft_rho = RHO;
  return p;
}

// the shape written from doc/model.rst: opening u past the elastic limit, kink at
// u1 = zeta del_el / (1 + psi rho), where the softening area 0.5 Ft u1 (1 + psi rho) is the
// linear law's 0.5 Ft del_el zeta
struct Shape {
  double Kn, Ft, de, u1, ur;
  Shape(const ConcreteParams &p, double S, double d0)
  {
    Kn = kn_of(p, S, d0);
    Ft = p.T * S;
    de = del_el_of(p, d0);
    u1 = p.zeta * de / (1.0 + PSI * RHO);
    ur = RHO * u1;
  }
  double force(double delta) const
  {
    if (delta <= de) return Kn * delta;
    const double u = delta - de;
    if (u <= u1) return Ft + (PSI * Ft - Ft) * (u / u1);
    if (u <= ur) return PSI * Ft * (ur - u) / (ur - u1);
    return 0.0;
  }
  // area under the curve up to dm by the trapezoid rule on n intervals per branch
  double area(double dm, int n = 200000) const
  {
    double a = 0.0;
    const double knots[4] = {0.0, de, de + u1, de + ur};
    for (int b = 0; b < 3; ++b) {
      const double x0 = knots[b], x1 = std::fmin(knots[b + 1], dm);
      if (x1 <= x0) break;
      const double h = (x1 - x0) / n;
      for (int i = 0; i < n; ++i) a += 0.5 * h * (force(x0 + i * h) + force(x0 + (i + 1) * h));
    }
    return a;
  }
};

}    // namespace

TEST(ConcreteBilinear, EnvelopeMatchesAnalyticShape)
{
  const ConcreteParams p = bilinear_params();
  const double S = surf();
  const Shape sh(p, S, D0);
  const double Kn = link_kn(p, S, D0);
  // the kink: 0.2 Ft at del_el + u1 (u1 = 4/2 del_el); rupture at del_el + 5 u1 = 11 del_el,
  // against 5 del_el for the linear law of the same zeta
  EXPECT_NEAR(rupture_opening(sh.de, p.zeta, PSI, RHO), 11.0 * sh.de, 1e-14 * sh.de);
  EXPECT_NEAR(rupture_opening(sh.de, p.zeta), 5.0 * sh.de, 1e-14 * sh.de);
  for (double f : {0.0, 0.3, 1.0, 1.0001, 1.7, 2.999, 3.0, 5.0, 8.2, 10.999, 11.0, 12.0, 30.0}) {
    const double d = f * sh.de;
    EXPECT_NEAR(tension_envelope(Kn, sh.Ft, p.zeta, d, PSI, RHO), sh.force(d), 8 * EPS * sh.Ft)
        << "delta = " << f << " del_el";
  }
  EXPECT_NEAR(tension_envelope(Kn, sh.Ft, p.zeta, 3.0 * sh.de, PSI, RHO), PSI * sh.Ft, 8 * EPS * sh.Ft);
  EXPECT_EQ(tension_envelope(Kn, sh.Ft, 0.0, 1.5 * sh.de, PSI, RHO), 0.0) << "zeta 0: brittle";
}

TEST(ConcreteBilinear, DissipationIsAreaLessSecantEnergy)
{
  const ConcreteParams p = bilinear_params();
  const double S = surf();
  const Shape sh(p, S, D0);
  const double G = link_fracture_energy(p, S, D0);
  // the same fracture energy as the linear law of this zeta: 0.5 T^2/E (1 + zeta) S D0
  EXPECT_NEAR(sh.area(sh.de + sh.ur), G, 1e-9 * G);
  for (double f : {0.5, 1.0, 1.4, 3.0, 3.5, 7.0, 10.9, 11.0, 20.0}) {
    const double dm = f * sh.de;
    const double expect = dm <= sh.de ? 0.0 : sh.area(dm) - 0.5 * sh.force(dm) * dm;
    EXPECT_NEAR(softening_dissipation(sh.Kn, sh.Ft, p.zeta, dm, PSI, RHO), expect, 1e-9 * G)
        << "dm = " << f << " del_el";
  }
}

TEST(ConcreteBilinear, PullToRuptureDissipatesTheFractureEnergy)
{
  const ConcreteParams p = bilinear_params();
  const double S = surf();
  const Shape sh(p, S, D0);
  const vec3 n = unit(vec3{2.0, 1.0, -2.0});
  const double del_r = sh.de + sh.ur;
  const double h = del_r / 5000.37, dt = 1.0e-7, v = h / dt;
  LinkState s;
  link_init(s, D0, S);
  PairKin k = pair_at_rest(D0 * n);
  k.vi = (-0.5 * v) * n;
  k.vj = (0.5 * v) * n;
  double w = 0.0, last_intact = 0.0, at_break = -1.0;
  int n_tail = 0;
  for (int step = 1; step < 5100; ++step) {
    k.d = (D0 + step * h) * n;
    const LinkResult r = concrete_link_step(p, k, s, dt);
    w += r.w_frac;
    if (r.event == EV_BREAK_TENSION) {
      at_break = r.delta;
      EXPECT_EQ(r.removed, 1);
      break;
    }
    ASSERT_EQ(r.event, EV_NONE) << "step " << step;
    // a rising opening always lies on the envelope (O(Ft) differences: a few ulp of Ft)
    EXPECT_NEAR(-r.Fn, sh.force(r.delta), 1e-12 * sh.Ft) << "step " << step;
    if (r.delta > sh.de + sh.u1) ++n_tail;
    last_intact = r.delta;
  }
  ASSERT_GT(at_break, 0.0);
  EXPECT_GT(n_tail, 3000) << "the tail is 4/5 of the softening opening";
  EXPECT_LE(last_intact, del_r * (1.0 + 1e-12));
  EXPECT_GT(at_break, del_r * (1.0 - 1e-12));
  const double G = link_fracture_energy(p, S, D0);
  EXPECT_NEAR(w, G, 1e-12 * G) << "the steps' dissipation telescopes to the link's energy";
}

TEST(ConcreteBilinear, UnloadsOnTheSecantFromTheTail)
{
  const ConcreteParams p = bilinear_params();
  const double S = surf();
  const Shape sh(p, S, D0);
  const vec3 n{0.0, 1.0, 0.0};
  const double dt = 1.0e-7;
  LinkState s;
  link_init(s, D0, S);
  const double dm = sh.de + 2.0 * sh.u1;    // on the tail
  double w = 0.0;
  const int N = 400;
  for (int i = 1; i <= N; ++i) {
    PairKin k = pair_at_rest((D0 + dm * i / N) * n);
    w += concrete_link_step(p, k, s, dt).w_frac;
  }
  const double G = link_fracture_energy(p, S, D0);
  EXPECT_NEAR(w, softening_dissipation(sh.Kn, sh.Ft, p.zeta, dm, PSI, RHO), 1e-12 * G);
  // back to half the opening and to a closed crack: secant force, nothing dissipated
  const double Ksec = sh.force(dm) / dm;
  PairKin k = pair_at_rest((D0 + 0.5 * dm) * n);
  LinkResult r = concrete_link_step(p, k, s, dt);
  EXPECT_NEAR(-r.Fn, Ksec * 0.5 * dm, 1e-9 * sh.Ft);
  EXPECT_EQ(r.w_frac, 0.0);
  EXPECT_NEAR(r.damage, 1.0 - Ksec / sh.Kn, 1e-12);
  k = pair_at_rest((D0 - 0.2 * sh.de) * n);
  r = concrete_link_step(p, k, s, dt);
  EXPECT_NEAR(r.Fn, sh.Kn * 0.2 * sh.de, 1e-6 * sh.Kn * 0.2 * sh.de) << "compression: full K_n";
  EXPECT_EQ(r.w_frac, 0.0);
}
