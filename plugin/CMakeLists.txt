# DEMCONCRETE as a LAMMPS plugin: demconcreteplugin.so (what "plugin load" opens: it checks the
# LAMMPS it is loaded into) and demconcrete_styles.so beside it (every DEMCONCRETE style), built
# against a LAMMPS that was built WITHOUT DEMCONCRETE. See doc/plugin.rst.
#
#   cmake -S plugin -B build-plugin/plugin -DLAMMPS_BUILD_DIR=<the LAMMPS CMake build directory>
#   cmake --build build-plugin/plugin
#
# The LAMMPS build directory gives everything: its source tree (headers of the core and of the
# BPM and GRANULAR packages our styles derive from), MPI or not, integer sizes, OpenMP, and its
# packages, which are checked. Without a build directory, give the source tree and the settings
# the LAMMPS was built with, as for LAMMPS's own plugins:
#   -DLAMMPS_SOURCE_DIR=<tree or tree/src> -DBUILD_MPI=on|off -DLAMMPS_SIZES=smallbig
cmake_minimum_required(VERSION 3.20)
project(demconcreteplugin LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "DEMCONCRETE plugin: configure in a build directory (cmake -S plugin -B <dir>)")
endif()
get_filename_component(DEM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
file(STRINGS ${DEM_ROOT}/CMakeLists.txt _dem_proj REGEX "^project\\(demconcrete VERSION")
string(REGEX REPLACE ".*VERSION ([0-9.]+).*" "\\1" DEM_VERSION "${_dem_proj}")

include(${DEM_ROOT}/cmake/DemDefaults.cmake)

# ---------------------------------------------------------------------------------------------
# the LAMMPS to load into: its build directory, or its source tree and settings by hand
set(LAMMPS_BUILD_DIR "" CACHE PATH "CMake build directory of the LAMMPS the plugin is loaded into")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "Source tree (top or src/) of that LAMMPS; read from LAMMPS_BUILD_DIR when given")

function(dem_lammps_cache var out)
  file(STRINGS ${LAMMPS_BUILD_DIR}/CMakeCache.txt _l REGEX "^${var}:[A-Z]+=")
  string(REGEX REPLACE "^${var}:[A-Z]+=" "" _l "${_l}")
  set(${out} "${_l}" PARENT_SCOPE)
endfunction()

if(LAMMPS_BUILD_DIR)
  get_filename_component(LAMMPS_BUILD_DIR "${LAMMPS_BUILD_DIR}" ABSOLUTE)
  if(NOT EXISTS ${LAMMPS_BUILD_DIR}/CMakeCache.txt)
    message(FATAL_ERROR "DEMCONCRETE plugin: LAMMPS_BUILD_DIR '${LAMMPS_BUILD_DIR}' is not a CMake build "
      "directory (no CMakeCache.txt). Give the directory LAMMPS was built in with CMake, or "
      "-DLAMMPS_SOURCE_DIR=<tree> with -DBUILD_MPI and -DLAMMPS_SIZES as that LAMMPS was built.")
  endif()
  dem_lammps_cache(demconcrete_SOURCE_DIR _dem_full)
  if(_dem_full)
    message(FATAL_ERROR "DEMCONCRETE plugin: '${LAMMPS_BUILD_DIR}' is a build of DEMCONCRETE itself "
      "(its LAMMPS has the DEMCONCRETE styles compiled in). The plugin is for a LAMMPS built without "
      "DEMCONCRETE; that build needs no plugin.")
  endif()
  dem_lammps_cache(lammps_SOURCE_DIR _src)
  if(NOT _src)
    message(FATAL_ERROR "DEMCONCRETE plugin: '${LAMMPS_BUILD_DIR}' is not a LAMMPS build directory "
      "(no lammps_SOURCE_DIR in its CMakeCache.txt)")
  endif()
  get_filename_component(_tree "${_src}/.." ABSOLUTE)
  set(LAMMPS_SOURCE_DIR "${_tree}" CACHE PATH "" FORCE)
  foreach(_v BUILD_MPI BUILD_OMP LAMMPS_SIZES BUILD_SHARED_LIBS)
    dem_lammps_cache(${_v} _val)
    set(${_v} "${_val}" CACHE STRING "as in ${LAMMPS_BUILD_DIR}" FORCE)
  endforeach()
  # the packages: BPM and GRANULAR (our classes derive from theirs), PLUGIN (the command)
  set(_missing)
  foreach(_pkg BPM GRANULAR PLUGIN)
    dem_lammps_cache(PKG_${_pkg} _on)
    if(NOT _on)
      list(APPEND _missing ${_pkg})
    endif()
  endforeach()
  if(_missing)
    string(REPLACE ";" " " _missing "${_missing}")
    message(FATAL_ERROR "DEMCONCRETE plugin: the LAMMPS in '${LAMMPS_BUILD_DIR}' lacks the package(s) "
      "${_missing}. DEMCONCRETE needs BPM, GRANULAR and PLUGIN: reconfigure that LAMMPS with "
      "-DPKG_BPM=on -DPKG_GRANULAR=on -DPKG_PLUGIN=on and build it again.")
  endif()
elseif(NOT LAMMPS_SOURCE_DIR)
  message(FATAL_ERROR "DEMCONCRETE plugin: say which LAMMPS to build against: "
    "-DLAMMPS_BUILD_DIR=<its CMake build directory>, or -DLAMMPS_SOURCE_DIR=<its source tree> "
    "with -DBUILD_MPI=on|off and -DLAMMPS_SIZES=smallbig|bigbig|smallsmall as it was built.")
else()
  find_package(MPI QUIET COMPONENTS CXX)
  option(BUILD_MPI "The LAMMPS was built with MPI" ${MPI_FOUND})
  option(BUILD_OMP "The LAMMPS was built with OpenMP" ON)
  set(LAMMPS_SIZES "smallbig" CACHE STRING "Integer sizes of that LAMMPS (smallbig, bigbig, smallsmall)")
endif()

get_filename_component(_tree "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
if(EXISTS "${_tree}/version.h" AND EXISTS "${_tree}/BPM")
  get_filename_component(_tree "${_tree}/.." ABSOLUTE)
endif()
if(NOT EXISTS "${_tree}/src/version.h" OR NOT EXISTS "${_tree}/src/BPM/bond_bpm.h"
   OR NOT EXISTS "${_tree}/src/GRANULAR/pair_gran_hooke_history.h")
  message(FATAL_ERROR "DEMCONCRETE plugin: '${_tree}' is not a LAMMPS source tree with the BPM and "
    "GRANULAR package sources (src/version.h, src/BPM/bond_bpm.h, src/GRANULAR/pair_gran_hooke_history.h)")
endif()
dem_lammps_version("${_tree}" DEM_LAMMPS
  "Build the plugin against a LAMMPS of one of those releases (built without DEMCONCRETE).")
set(DEM_LAMMPS_TREE ${_tree})

string(TOUPPER "${LAMMPS_SIZES}" _sizes)
if(NOT _sizes MATCHES "^(SMALLBIG|BIGBIG|SMALLSMALL)$")
  message(FATAL_ERROR "DEMCONCRETE plugin: LAMMPS_SIZES must be smallbig, bigbig or smallsmall, got '${LAMMPS_SIZES}'")
endif()
message(STATUS "DEMCONCRETE plugin: LAMMPS ${DEM_LAMMPS_STRING} from ${DEM_LAMMPS_TREE}; MPI ${BUILD_MPI}, "
  "OpenMP ${BUILD_OMP}, sizes ${LAMMPS_SIZES}")

# the LAMMPS interface: headers of the core and of the packages our classes derive from, and
# the definitions that fix the class layouts (as LAMMPS's own plugin interface does)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE ${DEM_LAMMPS_TREE}/src ${DEM_LAMMPS_TREE}/src/BPM
                                                    ${DEM_LAMMPS_TREE}/src/GRANULAR)
# DEMC_LAMMPS_VERSION: the release, for src/DEMCONCRETE/dem_lammps_compat.h
target_compile_definitions(lammps_headers INTERFACE LAMMPS_${_sizes} DEMC_LAMMPS_VERSION=${DEM_LAMMPS_NUMBER})
if(BUILD_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
else()
  target_include_directories(lammps_headers INTERFACE ${DEM_LAMMPS_TREE}/src/STUBS)
endif()
if(BUILD_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_compile_definitions(lammps_headers INTERFACE LAMMPS_OMP_COMPAT=4)
  target_link_libraries(lammps_headers INTERFACE OpenMP::OpenMP_CXX)
endif()

# CUDA (run style verlet/gpu): on when nvcc is found, as in the full build
dem_cuda_option()

add_subdirectory(${DEM_ROOT}/lib/demc ${CMAKE_BINARY_DIR}/demc)
find_package(Eigen3 REQUIRED NO_MODULE)
if(DEM_ENABLE_CUDA)
  enable_language(CUDA)
  add_subdirectory(${DEM_ROOT}/lib/gpu_dem ${CMAKE_BINARY_DIR}/gpu_dem)
endif()

# ---------------------------------------------------------------------------------------------
# demconcrete_styles.so: every DEMCONCRETE source; the styles are registered from the headers'
# own XxxStyle(name,Class) lines (the list below, generated here), as LAMMPS's style_*.h do
set(DEM_PKG_DIR ${DEM_ROOT}/src/DEMCONCRETE)
file(GLOB DEM_SOURCES CONFIGURE_DEPENDS ${DEM_PKG_DIR}/*.cpp ${DEM_PKG_DIR}/package_gpu/*.cpp)
file(GLOB _dem_headers CONFIGURE_DEPENDS ${DEM_PKG_DIR}/*.h ${DEM_PKG_DIR}/package_gpu/*.h)
set(_list "// generated by plugin/CMakeLists.txt: the DEMCONCRETE headers that declare a style\n")
foreach(_h ${_dem_headers})
  file(STRINGS ${_h} _decl REGEX "^(Pair|Bond|Compute|Fix|Command|Integrate)Style\\(")
  if(_decl)
    get_filename_component(_n ${_h} NAME)
    string(APPEND _list "#include \"${_n}\"\n")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/demconcrete_style_headers.h CONTENT "${_list}")

add_library(demconcrete_styles MODULE ${DEM_SOURCES} demconcrete_styles.cpp)
target_include_directories(demconcrete_styles PRIVATE ${DEM_PKG_DIR} ${DEM_PKG_DIR}/package_gpu
  ${DEM_ROOT}/lib/gpu_dem/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(demconcrete_styles PRIVATE lammps_headers demc Eigen3::Eigen)
target_compile_definitions(demconcrete_styles PRIVATE DEMC_VERSION="${DEM_VERSION}" DEMC_PLUGIN)
# the same arithmetic as the full build: no FMA contraction (CPU styles and CUDA kernels agree)
target_compile_options(demconcrete_styles PRIVATE -ffp-contract=off)
if(DEM_ENABLE_CUDA)
  target_link_libraries(demconcrete_styles PRIVATE gpu_dem)
  target_compile_definitions(demconcrete_styles PRIVATE DEMC_HAVE_CUDA)
endif()
# never unmapped: LAMMPS may hold objects of these classes (a run style, internal fixes) past
# the unloading of the styles (plugin clear, clear, exit)
target_link_options(demconcrete_styles PRIVATE -Wl,-z,nodelete)

# demconcreteplugin.so: the loader; it uses only LAMMPS's library interface and Error before
# it has checked the LAMMPS it was loaded into
add_library(demconcreteplugin MODULE demconcreteplugin.cpp)
target_include_directories(demconcreteplugin PRIVATE ${DEM_LAMMPS_TREE}/src/PLUGIN)
target_link_libraries(demconcreteplugin PRIVATE lammps_headers ${CMAKE_DL_LIBS})
string(REPLACE ";" ", " _dem_releases "${DEM_LAMMPS_RELEASES}")
target_compile_definitions(demconcreteplugin PRIVATE DEMC_VERSION="${DEM_VERSION}"
  DEMC_LAMMPS_STRING="${DEM_LAMMPS_STRING}" DEMC_LAMMPS_RELEASES="${_dem_releases}"
  DEMC_PLUGIN_MPI=$<BOOL:${BUILD_MPI}>)
add_dependencies(demconcreteplugin demconcrete_styles)
set_target_properties(demconcreteplugin demconcrete_styles PROPERTIES PREFIX "" SUFFIX ".so")
