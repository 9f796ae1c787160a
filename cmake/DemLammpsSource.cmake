# Locate the LAMMPS 4Feb2025 source tree: the user's own (-DLAMMPS_SOURCE_DIR=<tree or tree/src>)
# or Debian's source package, fetched once into DEM_CACHE_DIR (outside the build tree).
set(DEM_LAMMPS_VERSION_EXPECTED "4 Feb 2025")
if(DEFINED ENV{XDG_CACHE_HOME})
  set(_dem_cache_default "$ENV{XDG_CACHE_HOME}/demconcrete")
else()
  set(_dem_cache_default "$ENV{HOME}/.cache/demconcrete")
endif()
set(DEM_CACHE_DIR "${_dem_cache_default}" CACHE PATH "Where the LAMMPS source package is cached")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "Your own LAMMPS 4Feb2025 tree (its top or its src/); empty: fetch Debian's")

if(LAMMPS_SOURCE_DIR)
  get_filename_component(_tree "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
  if(EXISTS "${_tree}/version.h" AND EXISTS "${_tree}/../cmake/CMakeLists.txt")
    get_filename_component(_tree "${_tree}/.." ABSOLUTE)
  endif()
else()
  message(STATUS "DEMCONCRETE: looking for LAMMPS source in ${DEM_CACHE_DIR}")
  execute_process(COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/fetch_lammps_source.sh ${DEM_CACHE_DIR}
                  OUTPUT_VARIABLE _tree ERROR_VARIABLE _err RESULT_VARIABLE _rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "DEMCONCRETE: no LAMMPS source tree.\n${_err}\n"
      "Either give network access to a Debian mirror (apt) so the source package can be fetched, "
      "or configure with -DLAMMPS_SOURCE_DIR=<path to a LAMMPS 4Feb2025 tree>.")
  endif()
endif()

if(NOT EXISTS "${_tree}/src/version.h" OR NOT EXISTS "${_tree}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "DEMCONCRETE: '${_tree}' is not a LAMMPS source tree "
    "(no src/version.h or cmake/CMakeLists.txt). Point -DLAMMPS_SOURCE_DIR at a LAMMPS ${DEM_LAMMPS_VERSION_EXPECTED} tree.")
endif()
file(STRINGS "${_tree}/src/version.h" _ver REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*LAMMPS_VERSION \"([^\"]*)\".*" "\\1" _ver "${_ver}")
if(NOT _ver STREQUAL DEM_LAMMPS_VERSION_EXPECTED)
  message(FATAL_ERROR "DEMCONCRETE: LAMMPS tree '${_tree}' is version '${_ver}'; "
    "DEMCONCRETE needs LAMMPS '${DEM_LAMMPS_VERSION_EXPECTED}'. Use that version, "
    "or leave LAMMPS_SOURCE_DIR empty to fetch it.")
endif()
set(DEM_LAMMPS_TREE "${_tree}")
message(STATUS "DEMCONCRETE: LAMMPS ${_ver} from ${DEM_LAMMPS_TREE}")
