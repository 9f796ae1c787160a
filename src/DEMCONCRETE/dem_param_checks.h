/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   What is wrong with a law's parameters as stored (restart files): the ranges the bond_coeff
   and pair_coeff parsers enforce, and finite values. An empty string when they are valid.
------------------------------------------------------------------------- */

#ifndef LMP_DEM_PARAM_CHECKS_H
#define LMP_DEM_PARAM_CHECKS_H

#include "demc/any_link.h"
#include "demc/concrete_link.h"
#include "demc/contact.h"
#include "demc/interface_link.h"
#include "demc/steel_link.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace DEMC {

  inline std::string bad_value(const char *name, double v, const char *range)
  {
    return std::string(name) + " = " + std::to_string(v) + " (must be " + range + ")";
  }

#define DEMC_REQUIRE(cond, name, v, range) \
  if (!(std::isfinite((double) (v)) && (cond))) return bad_value(name, v, range)

  inline std::string param_problem(const demc::ConcreteParams &p)
  {
    DEMC_REQUIRE(p.E > 0, "E", p.E, "> 0");
    DEMC_REQUIRE(p.rs >= 0, "rs", p.rs, ">= 0");
    DEMC_REQUIRE(p.T > 0, "T", p.T, "> 0");
    DEMC_REQUIRE(p.C0 >= 0, "C0", p.C0, ">= 0");
    DEMC_REQUIRE(p.tan_phi_i >= 0, "tan phi_i", p.tan_phi_i, ">= 0");
    DEMC_REQUIRE(p.tan_phi_c >= 0, "tan phi_c", p.tan_phi_c, ">= 0");
    DEMC_REQUIRE(p.zeta >= 0, "zeta", p.zeta, ">= 0");
    if (p.soft_rho > 1) {
      DEMC_REQUIRE(p.soft_psi > 0 && p.soft_psi <= (p.soft_rho - 1) / p.soft_rho, "softening psi",
                   p.soft_psi, "in (0, (rho - 1)/rho]");
    }
    if (p.rate) {
      DEMC_REQUIRE(p.rate_tau > 0, "rate tau", p.rate_tau, "> 0");
      DEMC_REQUIRE(p.dif_max >= 1, "rate dif_max", p.dif_max, ">= 1");
    }
    return "";
  }

  inline std::string param_problem(const demc::SteelParams &p)
  {
    DEMC_REQUIRE(p.Es > 0, "Es", p.Es, "> 0");
    DEMC_REQUIRE(p.Gs > 0, "Gs", p.Gs, "> 0");
    DEMC_REQUIRE(p.fy > 0, "fy", p.fy, "> 0");
    DEMC_REQUIRE(p.Eh >= 0 && p.Eh < p.Es, "Eh", p.Eh, "in [0, Es)");
    DEMC_REQUIRE(p.eps_u > 0, "eps_u", p.eps_u, "> 0");
    DEMC_REQUIRE(p.phi > 0, "phi", p.phi, "> 0");
    return "";
  }

  inline std::string param_problem(const demc::InterfaceParams &p)
  {
    DEMC_REQUIRE(p.tau_max > 0, "tau_max", p.tau_max, "> 0");
    DEMC_REQUIRE(p.s1 > 0, "s1", p.s1, "> 0");
    DEMC_REQUIRE(p.s2 >= p.s1, "s2", p.s2, ">= s1");
    DEMC_REQUIRE(p.s3 >= p.s2, "s3", p.s3, ">= s2");
    DEMC_REQUIRE(p.tau_f >= 0 && p.tau_f <= p.tau_max, "tau_f", p.tau_f, "in [0, tau_max]");
    DEMC_REQUIRE(p.alpha > 0 && p.alpha <= 1, "alpha", p.alpha, "in (0, 1]");
    DEMC_REQUIRE(p.s0 > 0 && p.s0 < p.s1, "s0", p.s0, "in (0, s1)");
    DEMC_REQUIRE(p.perimeter_length > 0, "pi phi Ls", p.perimeter_length, "> 0");
    DEMC_REQUIRE(p.E > 0, "E", p.E, "> 0");
    DEMC_REQUIRE(p.rs >= 0, "rs", p.rs, ">= 0");
    DEMC_REQUIRE(p.sigma_bearing > 0, "sigma_bearing", p.sigma_bearing, "> 0");
    DEMC_REQUIRE(p.T > 0, "T", p.T, "> 0");
    DEMC_REQUIRE(p.zeta >= 0, "zeta", p.zeta, ">= 0");
    return "";
  }

  inline std::string param_problem(const demc::ContactParams &p)
  {
    DEMC_REQUIRE(p.E > 0, "E", p.E, "> 0");
    DEMC_REQUIRE(p.rs >= 0, "rs", p.rs, ">= 0");
    DEMC_REQUIRE(p.tan_phi_c >= 0, "tan phi_c", p.tan_phi_c, ">= 0");
    DEMC_REQUIRE(p.beta >= 0 && p.beta <= 1, "damping", p.beta, "in [0, 1]");
    return "";
  }

  // dem/link: the law of the type, and its coefficients
  inline std::string param_problem(const demc::AnyLinkParams &p)
  {
    if (p.law == demc::LAW_CONCRETE) return param_problem(p.concrete);
    if (p.law == demc::LAW_STEEL) return param_problem(p.steel);
    if (p.law == demc::LAW_INTERFACE) return param_problem(p.iface);
    return "law (none of concrete, steel, interface)";
  }

#undef DEMC_REQUIRE

}    // namespace DEMC
}    // namespace LAMMPS_NS

#endif
