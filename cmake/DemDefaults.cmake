# Defaults of every DEMCONCRETE CMake project (the full build and the plugin): ccache whenever
# present (the setup script installs it), Release unless a build type is given, the CUDA option.
find_program(DEM_CCACHE ccache)
if(DEM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${DEM_CCACHE} CACHE STRING "")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DEM_CCACHE} CACHE STRING "")
  set(CMAKE_CUDA_COMPILER_LAUNCHER ${DEM_CCACHE} CACHE STRING "")
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# DEM_ENABLE_CUDA (lib/gpu_dem, run style verlet/gpu): on when nvcc is found, unless
# -DDEM_ENABLE_CUDA=off; DEM_CUDA_ARCH: '90' = sm_90 SASS + compute_90 PTX
macro(dem_cuda_option)
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    set(_dem_cuda_default ON)
  else()
    set(_dem_cuda_default OFF)
  endif()
  option(DEM_ENABLE_CUDA "Build lib/gpu_dem (CUDA, run style verlet/gpu)" ${_dem_cuda_default})
  set(DEM_CUDA_ARCH "90" CACHE STRING "CUDA architectures for lib/gpu_dem (CMake syntax)")
endmacro()

# The LAMMPS releases DEMCONCRETE supports, as their src/version.h spells them (the first is the
# default that tools/fetch_lammps_source.sh fetches). What differs between them for the styles
# is in src/DEMCONCRETE/dem_lammps_compat.h.
set(DEM_LAMMPS_RELEASES "4 Feb 2025;4 Jul 2026")

# dem_lammps_version(<tree> <prefix> <what to do otherwise>): the version of the LAMMPS source
# tree <tree> (its src/version.h): <prefix>_STRING ("4 Jul 2026"), <prefix>_NAME ("4Jul2026", as
# DEM_LAMMPS_VERSION and the fetch script name it), <prefix>_NUMBER (20260704, as LAMMPS's
# lammps_version() gives it; the styles' DEMC_LAMMPS_VERSION), <prefix>_PYTHON ("2026.7.4").
# A release not in DEM_LAMMPS_RELEASES stops the configure step with an error naming them.
function(dem_lammps_version tree prefix otherwise)
  file(STRINGS "${tree}/src/version.h" _v REGEX "define LAMMPS_VERSION ")
  string(REGEX REPLACE ".*LAMMPS_VERSION \"([^\"]*)\".*" "\\1" _v "${_v}")
  string(REPLACE ";" ", " _all "${DEM_LAMMPS_RELEASES}")
  if(NOT _v IN_LIST DEM_LAMMPS_RELEASES)
    message(FATAL_ERROR "DEMCONCRETE: the LAMMPS tree '${tree}' is version '${_v}'; DEMCONCRETE "
      "supports the LAMMPS releases ${_all} (the classes its styles derive from are those of "
      "these releases). ${otherwise}")
  endif()
  string(REGEX REPLACE "^([0-9]+) ([A-Za-z]+) ([0-9]+)$" "\\3;\\2;\\1" _d "${_v}")
  list(GET _d 0 _y)
  list(GET _d 1 _m)
  list(GET _d 2 _dd)
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months ${_m} _mi)
  math(EXPR _mi "${_mi} + 1")
  math(EXPR _num "${_y} * 10000 + ${_mi} * 100 + ${_dd}")
  string(REPLACE " " "" _name "${_v}")
  set(${prefix}_STRING "${_v}" PARENT_SCOPE)
  set(${prefix}_NAME "${_name}" PARENT_SCOPE)
  set(${prefix}_NUMBER "${_num}" PARENT_SCOPE)
  set(${prefix}_PYTHON "${_y}.${_mi}.${_dd}" PARENT_SCOPE)
endfunction()
