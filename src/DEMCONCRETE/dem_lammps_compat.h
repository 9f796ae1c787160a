/* -*- c++ -*- ----------------------------------------------------------
   DEMCONCRETE package for LAMMPS: discrete element model of concrete.
   The LAMMPS releases the styles are written for, and what differs between them: every test of
   the LAMMPS version in the C++ code is a macro of this header (the list of releases is
   DEM_LAMMPS_RELEASES in cmake/DemDefaults.cmake; the CMake projects refuse any other).
   DEMC_LAMMPS_VERSION is the release's date as lammps_version() gives it (20250204 for
   4 Feb 2025, 20260704 for 4 Jul 2026), defined by the CMake projects from the tree's
   src/version.h for every object that includes the styles' headers.
------------------------------------------------------------------------- */

#ifndef LMP_DEM_LAMMPS_COMPAT_H
#define LMP_DEM_LAMMPS_COMPAT_H

#ifndef DEMC_LAMMPS_VERSION
#error "DEMC_LAMMPS_VERSION is not defined: build DEMCONCRETE with its CMake projects (the full build or plugin/)"
#endif

// LAMMPS 4Jul2026: BondBPM::store_data() (the reference state of the bonds without one) is a
// pure virtual that BondBPM::pre_compute() calls once, and pre_compute()/post_compute() frame
// every BPM bond style's compute(): history compression under bond_style hybrid, and the count
// of the bonds broken (BondBPM::nbroken, taken off atom->nbonds, so that thermo's "bonds" counts
// the intact ones). LAMMPS 4Feb2025 leaves all of it to the style and never lowers atom->nbonds.
#define DEMC_LAMMPS_BPM_COMPUTE_FRAME (DEMC_LAMMPS_VERSION >= 20260704)

// LAMMPS 4Jul2026: Domain::minimum_image() takes the caller's file and line (for its error)
#if DEMC_LAMMPS_VERSION >= 20260704
#define DEMC_MINIMUM_IMAGE(domain, dx, dy, dz) (domain)->minimum_image(FLERR, dx, dy, dz)
#else
#define DEMC_MINIMUM_IMAGE(domain, dx, dy, dz) (domain)->minimum_image(dx, dy, dz)
#endif

// LAMMPS 4Jul2026: the plugin interface registers run styles ("run", a v2 creator), keeps them
// through "clear" (as every plugin style: "clear" no longer unloads plugins) and "plugin unload
// run <name>" removes one; LAMMPS 4Feb2025 has no run styles in its plugin interface
#define DEMC_LAMMPS_PLUGIN_RUN_STYLES (DEMC_LAMMPS_VERSION >= 20260704)

#endif
