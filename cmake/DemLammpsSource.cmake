# Locate the LAMMPS source tree: the user's own (-DLAMMPS_SOURCE_DIR=<tree or tree/src>), or
# Debian's source package of the release DEM_LAMMPS_VERSION (4Feb2025, the default, or 4Jul2026;
# or a tarball of the user's: DEM_LAMMPS_TARBALL with DEM_LAMMPS_SHA256), fetched once into
# DEM_CACHE_DIR (outside the build tree) by tools/fetch_lammps_source.sh.
# Sets DEM_LAMMPS_TREE and DEM_LAMMPS_{STRING,NAME,NUMBER,PYTHON} (dem_lammps_version).
if(DEFINED ENV{XDG_CACHE_HOME})
  set(_dem_cache_default "$ENV{XDG_CACHE_HOME}/demconcrete")
else()
  set(_dem_cache_default "$ENV{HOME}/.cache/demconcrete")
endif()
if(DEFINED ENV{DEM_LAMMPS_VERSION} AND NOT "$ENV{DEM_LAMMPS_VERSION}" STREQUAL "")
  set(_dem_release_default "$ENV{DEM_LAMMPS_VERSION}")
else()
  list(GET DEM_LAMMPS_RELEASES 0 _dem_release_default)
  string(REPLACE " " "" _dem_release_default "${_dem_release_default}")
endif()
string(REPLACE " " "" _dem_releases "${DEM_LAMMPS_RELEASES}")
string(REPLACE ";" " or " _dem_releases_or "${_dem_releases}")
set(DEM_CACHE_DIR "${_dem_cache_default}" CACHE PATH "Where the LAMMPS source package is cached")
set(DEM_LAMMPS_VERSION "${_dem_release_default}" CACHE STRING
  "LAMMPS release to fetch when LAMMPS_SOURCE_DIR is empty: ${_dem_releases_or}")
set_property(CACHE DEM_LAMMPS_VERSION PROPERTY STRINGS ${_dem_releases})
set(DEM_LAMMPS_TARBALL "$ENV{DEM_LAMMPS_TARBALL}" CACHE STRING
  "Your own LAMMPS source tarball (path or URL) to fetch instead of Debian's; needs DEM_LAMMPS_SHA256")
set(DEM_LAMMPS_SHA256 "$ENV{DEM_LAMMPS_SHA256}" CACHE STRING "The sha256 of DEM_LAMMPS_TARBALL")
set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "Your own LAMMPS tree (its top or its src/) of a supported release; empty: fetch DEM_LAMMPS_VERSION")

if(LAMMPS_SOURCE_DIR)
  get_filename_component(_tree "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
  if(EXISTS "${_tree}/version.h" AND EXISTS "${_tree}/../cmake/CMakeLists.txt")
    get_filename_component(_tree "${_tree}/.." ABSOLUTE)
  endif()
else()
  message(STATUS "DEMCONCRETE: looking for LAMMPS ${DEM_LAMMPS_VERSION} source in ${DEM_CACHE_DIR}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "DEM_LAMMPS_TARBALL=${DEM_LAMMPS_TARBALL}"
                          "DEM_LAMMPS_SHA256=${DEM_LAMMPS_SHA256}"
                          bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/fetch_lammps_source.sh
                          ${DEM_CACHE_DIR} ${DEM_LAMMPS_VERSION}
                  OUTPUT_VARIABLE _tree ERROR_VARIABLE _err RESULT_VARIABLE _rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "DEMCONCRETE: no LAMMPS source tree.\n${_err}\n"
      "Either give network access to a Debian mirror (apt) so the source package can be fetched, "
      "or configure with -DLAMMPS_SOURCE_DIR=<path to a LAMMPS tree of ${_dem_releases_or}>.")
  endif()
endif()

if(NOT EXISTS "${_tree}/src/version.h" OR NOT EXISTS "${_tree}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "DEMCONCRETE: '${_tree}' is not a LAMMPS source tree "
    "(no src/version.h or cmake/CMakeLists.txt). Point -DLAMMPS_SOURCE_DIR at a LAMMPS tree of "
    "${_dem_releases_or}.")
endif()
dem_lammps_version("${_tree}" DEM_LAMMPS
  "Use a tree of one of them, or leave LAMMPS_SOURCE_DIR empty to fetch one "
  "(-DDEM_LAMMPS_VERSION=${_dem_releases_or}).")
# one build folder, one LAMMPS: LAMMPS's own cache entries of this folder are those of its tree
if(DEFINED DEM_LAMMPS_CONFIGURED_TREE AND NOT DEM_LAMMPS_CONFIGURED_TREE STREQUAL _tree)
  if(LAMMPS_SOURCE_DIR)
    set(_back "-DLAMMPS_SOURCE_DIR=${DEM_LAMMPS_CONFIGURED_TREE}")
  else()
    dem_lammps_version("${DEM_LAMMPS_CONFIGURED_TREE}" _DEM_OLD "")
    set(_back "-DDEM_LAMMPS_VERSION=${_DEM_OLD_NAME}")
  endif()
  message(FATAL_ERROR "DEMCONCRETE: this build folder (${CMAKE_BINARY_DIR}) was configured with the "
    "LAMMPS tree '${DEM_LAMMPS_CONFIGURED_TREE}', now '${_tree}' (LAMMPS ${DEM_LAMMPS_STRING}) is "
    "asked for. Use a new build folder for another LAMMPS (e.g. tools/build.sh build-${DEM_LAMMPS_NAME} "
    "-DDEM_LAMMPS_VERSION=${DEM_LAMMPS_NAME}), or configure this one again with ${_back}.")
endif()
set(DEM_LAMMPS_CONFIGURED_TREE "${_tree}" CACHE INTERNAL "the LAMMPS tree of this build folder")
set(DEM_LAMMPS_TREE "${_tree}")
message(STATUS "DEMCONCRETE: LAMMPS ${DEM_LAMMPS_STRING} from ${DEM_LAMMPS_TREE}")
