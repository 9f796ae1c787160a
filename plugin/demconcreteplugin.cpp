/* ----------------------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   The plugin's loader (demconcreteplugin.so, what "plugin load" opens or LAMMPS_PLUGIN_PATH
   finds): it checks the LAMMPS it was loaded into with LAMMPS's library interface only, then
   opens demconcrete_styles.so from its own folder and registers the styles. Loading the styles
   directly into an unsuitable LAMMPS would fail in the dynamic linker (LAMMPS only logs that and
   goes on), or work with other class layouts; this way the input stops with an error that says
   what is wrong.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "error.h"
#include "lammps.h"
#include "library.h"
#include "lmptype.h"
#include "plugin.h"

#include <dlfcn.h>
#include <string>

using namespace LAMMPS_NS;

namespace {
const char *const styles_file = "demconcrete_styles.so";

std::string own_folder()
{
  Dl_info info;
  if (dladdr((void *) &own_folder, &info) == 0 || info.dli_fname == nullptr) return ".";
  std::string path = info.dli_fname;
  auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}
}    // namespace

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = (LAMMPS *) ptr;

  // the release whose class layouts the styles were compiled against (DEMC_LAMMPS_VERSION, as
  // lammps_version() counts: 20260704 for 4 Jul 2026); each supported release needs its own
  // build. (Until this check only the library interface and LAMMPS::error are used: the LAMMPS
  // class has the same members in all supported releases.)
  const int version = lammps_version(ptr);
  if (version != DEMC_LAMMPS_VERSION)
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: compiled for LAMMPS {} ({}), loaded into LAMMPS {}; a "
                    "plugin build runs only in the LAMMPS release it was built against (supported "
                    "releases: {}): build the plugin (plugin/) against this LAMMPS's build "
                    "directory",
                    DEMC_LAMMPS_STRING, DEMC_LAMMPS_VERSION, version, DEMC_LAMMPS_RELEASES);

  // the packages whose classes the styles derive from (a missing one would make the styles
  // library fail in the dynamic linker)
  std::string missing;
  for (const char *pkg : {"BPM", "GRANULAR"})
    if (!lammps_config_has_package(pkg)) missing += std::string(missing.empty() ? "" : ", ") + pkg;
  if (!missing.empty())
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: this LAMMPS lacks the package(s) {}. DEMCONCRETE's styles "
                    "derive from the BPM and GRANULAR packages: rebuild LAMMPS with -DPKG_BPM=on "
                    "-DPKG_GRANULAR=on -DPKG_PLUGIN=on",
                    missing);

  // the same MPI choice (and MPI library, as far as the size of MPI_Comm tells) and integer
  // sizes as this LAMMPS
  const int host_mpi = lammps_config_has_mpi_support();    // 0: serial (STUBS), else sizeof(MPI_Comm)
  if ((host_mpi != 0) != (DEMC_PLUGIN_MPI != 0))
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: compiled {} MPI, but this LAMMPS is built {} MPI; build the "
                    "plugin with -DBUILD_MPI={} (or against this LAMMPS's build directory)",
                    DEMC_PLUGIN_MPI ? "with" : "without", host_mpi ? "with" : "without",
                    host_mpi ? "on" : "off");
#if DEMC_PLUGIN_MPI
  if (host_mpi != (int) sizeof(MPI_Comm))
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: compiled with another MPI library than this LAMMPS's "
                    "(MPI_Comm of {} bytes here, {} there); build both with the same MPI",
                    sizeof(MPI_Comm), host_mpi);
#endif
  if (lammps_extract_setting(ptr, "tagint") != (int) sizeof(tagint) ||
      lammps_extract_setting(ptr, "bigint") != (int) sizeof(bigint) ||
      lammps_extract_setting(ptr, "imageint") != (int) sizeof(imageint))
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: compiled for other integer sizes (tagint {}, bigint {}, "
                    "imageint {} bytes) than this LAMMPS's (tagint {}, bigint {}, imageint {}); "
                    "build it with this LAMMPS's -DLAMMPS_SIZES",
                    sizeof(tagint), sizeof(bigint), sizeof(imageint),
                    lammps_extract_setting(ptr, "tagint"), lammps_extract_setting(ptr, "bigint"),
                    lammps_extract_setting(ptr, "imageint"));

  // a LAMMPS that has DEMCONCRETE compiled in needs no plugin (and would have two copies)
  if (lammps_has_style(ptr, "bond", "dem/link") && plugin_find("bond", "dem/link") < 0)
    lmp->error->all(FLERR,
                    "DEMCONCRETE plugin: this LAMMPS has the DEMCONCRETE styles compiled in; the "
                    "plugin is for a LAMMPS built without DEMCONCRETE");

  const std::string path = own_folder() + "/" + styles_file;
  dlerror();
  void *styles = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (styles == nullptr) {
    const char *why = dlerror();
    lmp->error->all(FLERR, "DEMCONCRETE plugin: cannot open {} (it must lie beside demconcreteplugin.so): {}",
                    path, why ? why : "unknown error");
  }
  dlerror();
  auto reg = (void (*)(void *, void *, void *)) dlsym(styles, "demconcrete_register");
  if (reg == nullptr)
    lmp->error->all(FLERR, "DEMCONCRETE plugin: {} has no demconcrete_register(): not a DEMCONCRETE styles library",
                    path);
  // LAMMPS counts the styles against the loader's handle; the styles library is never closed
  (*reg)(ptr, handle, regfunc);
}
