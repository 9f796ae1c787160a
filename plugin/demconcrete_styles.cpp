/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   The styles of the plugin (demconcrete_styles.so): registered with LAMMPS by
   demconcrete_register(), which the loader (demconcreteplugin.so) calls once it has checked the
   LAMMPS it was loaded into.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "dem_lammps_compat.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "version.h"

#include <string>

// the class definitions of every header that declares a style
#include "demconcrete_style_headers.h"    // IWYU pragma: keep

using namespace LAMMPS_NS;

namespace {

template <class T> Pair *pair_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Bond *bond_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Compute *compute_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Command *command_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Integrate *integrate_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

struct Registrar {
  LAMMPS *lmp;
  void *handle;
  lammpsplugin_regfunc regfunc;

  void add(const char *style, const char *name, const char *info, void *creator, bool v2)
  {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    plugin.author = "DEMCONCRETE";
    if (v2)
      plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
    else
      plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
    plugin.handle = handle;
    (*regfunc)(&plugin, lmp);
  }
};

}    // namespace

#define DEMC_INFO(kind, key) "DEMCONCRETE " kind " style " #key " v" DEMC_VERSION

extern "C" void demconcrete_register(void *ptr, void *handle, void *regfunc)
{
  auto lmp = (LAMMPS *) ptr;
  Registrar reg{lmp, handle, (lammpsplugin_regfunc) regfunc};

#define PAIR_CLASS
#define PairStyle(key, Class) \
  reg.add("pair", #key, DEMC_INFO("pair", key), (void *) &pair_creator<Class>, false);
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef PairStyle
#undef PAIR_CLASS

#define BOND_CLASS
#define BondStyle(key, Class) \
  reg.add("bond", #key, DEMC_INFO("bond", key), (void *) &bond_creator<Class>, false);
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef BondStyle
#undef BOND_CLASS

#define COMPUTE_CLASS
#define ComputeStyle(key, Class) \
  reg.add("compute", #key, DEMC_INFO("compute", key), (void *) &compute_creator<Class>, true);
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef ComputeStyle
#undef COMPUTE_CLASS

  // fix GPU ("package gpu", -sf gpu: the settings of verlet/gpu) only where LAMMPS's own GPU
  // package is absent: as in the full build, LAMMPS's fix GPU takes the command otherwise
  const bool host_gpu_fix = lmp->modify->fix_map->count("GPU") > 0;
#define FIX_CLASS
#define FixStyle(key, Class)                                                              \
  if (std::string(#key) != "GPU" || !host_gpu_fix)                                        \
    reg.add("fix", #key, DEMC_INFO("fix", key), (void *) &fix_creator<Class>, true);
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef FixStyle
#undef FIX_CLASS

#define COMMAND_CLASS
#define CommandStyle(key, Class) \
  reg.add("command", #key, DEMC_INFO("command", key), (void *) &command_creator<Class>, false);
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef CommandStyle
#undef COMMAND_CLASS

  // run styles: plugin styles of category "run" where LAMMPS's plugin interface has it
  // (4Jul2026: "plugin list" shows them, "plugin unload run <name>" removes them, "clear" keeps
  // them); otherwise (4Feb2025) they go straight into the run style table
  // (Update::integrate_map, public), as LAMMPS's own style_integrate.h entries do. Either way
  // the code stays mapped (demconcrete_styles.so is never unloaded), so an integrator of ours
  // that LAMMPS still holds after "plugin clear" or "clear" stays valid.
#define INTEGRATE_CLASS
#if DEMC_LAMMPS_PLUGIN_RUN_STYLES
#define IntegrateStyle(key, Class) \
  reg.add("run", #key, DEMC_INFO("run", key), (void *) &integrate_creator<Class>, true);
#else
#define IntegrateStyle(key, Class) (*lmp->update->integrate_map)[#key] = &integrate_creator<Class>;
#endif
#include "demconcrete_style_headers.h"    // IWYU pragma: keep
#undef IntegrateStyle
#undef INTEGRATE_CLASS

  // with the gpu suffix on (-sf gpu, which needs the plugin loaded at start-up through
  // LAMMPS_PLUGIN_PATH), LAMMPS made its default run style before the plugin was there: make it
  // again, so that the default "verlet" becomes verlet/gpu as in the full build
  auto is_gpu = [](const char *s) { return s && std::string(s) == "gpu"; };
  if (lmp->suffix_enable && (is_gpu(lmp->suffix) || is_gpu(lmp->suffix2)) && lmp->update->integrate_style &&
      std::string(lmp->update->integrate_style) == "verlet") {
    char verlet[] = "verlet";
    char *arg[] = {verlet};
    lmp->update->create_integrate(1, arg, 1);
  }
}
