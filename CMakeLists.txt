# DEMCONCRETE: discrete element model of (reinforced) concrete under impact, built into LAMMPS.
cmake_minimum_required(VERSION 3.20)
project(demconcrete VERSION 0.1.0 LANGUAGES C CXX)

include(cmake/DemDefaults.cmake)

include(cmake/DemLammpsSource.cmake)

# LAMMPS configuration that DEMCONCRETE needs (user may still override on the command line)
option(BUILD_SHARED_LIBS "Build shared liblammps (needed by the Python module)" ON)
option(BUILD_OMP "Build with OpenMP" ON)
foreach(_pkg MOLECULE GRANULAR BPM PLUGIN)
  set(PKG_${_pkg} ON CACHE BOOL "LAMMPS package ${_pkg} (required by DEMCONCRETE)" FORCE)
endforeach()
option(DEM_ENABLE_TESTING "Build the DEMCONCRETE test suite (needs GoogleTest and pytest)" ON)

# CUDA: on when nvcc is found, unless -DDEM_ENABLE_CUDA=off
dem_cuda_option()

# 1) DEMCONCRETE styles join LAMMPS's global style lists before LAMMPS writes style_*.h
include(${DEM_LAMMPS_TREE}/cmake/Modules/StyleHeaderUtils.cmake)
set(DEM_PKG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/DEMCONCRETE)
RegisterStyles(${DEM_PKG_DIR})
RegisterPackages(${DEM_PKG_DIR})
# "package gpu" / -sf gpu for the device-resident step: our fix GPU, unless LAMMPS's own GPU
# package is built (its fix GPU takes the command; verlet/gpu reads the defaults then)
set(DEM_PKG_GPU_DIR ${DEM_PKG_DIR}/package_gpu)
if(NOT PKG_GPU)
  RegisterStyles(${DEM_PKG_GPU_DIR})
endif()

# 2) the unmodified LAMMPS CMake project (targets lammps, lmp)
add_subdirectory(${DEM_LAMMPS_TREE}/cmake ${CMAKE_BINARY_DIR}/lammps)
# <build>/demc-mpiexec, the MPI launcher of this build (FindMPI's, as LAMMPS found it)
include(cmake/DemMpiLauncher.cmake)

# 3) the laws (header-only target demc), then our sources into liblammps
add_subdirectory(lib/demc)
find_package(Eigen3 REQUIRED NO_MODULE)
file(GLOB DEM_SOURCES CONFIGURE_DEPENDS ${DEM_PKG_DIR}/*.cpp)
if(NOT PKG_GPU)
  file(GLOB _dem_pkg_gpu CONFIGURE_DEPENDS ${DEM_PKG_GPU_DIR}/*.cpp)
  list(APPEND DEM_SOURCES ${_dem_pkg_gpu})
endif()
target_sources(lammps PRIVATE ${DEM_SOURCES})
# src/ for the "DEMCONCRETE/<file>.h" includes of the generated packages_*.h; lib/gpu_dem/include
# for the engine's plain C++ interface (gpu_dem/engine.h), which run style verlet/gpu names
# with and without CUDA
target_include_directories(lammps PRIVATE ${DEM_PKG_DIR} ${DEM_PKG_GPU_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src
                                          ${CMAKE_CURRENT_SOURCE_DIR}/lib/gpu_dem/include)
# the LAMMPS release for every object of lammps (dem_lammps_compat.h): LAMMPS's style lists
# include our style headers; only the preprocessed text changes, so ccache still finds
# LAMMPS's own objects (in preprocessor mode, which does not hash -D and -I options)
target_compile_definitions(lammps PRIVATE DEMC_LAMMPS_VERSION=${DEM_LAMMPS_NUMBER})
# the laws (target demc) for every object of lammps: LAMMPS's style lists (force.cpp, modify.cpp,
# ...) include our style headers, which include the laws
target_link_libraries(lammps PRIVATE demc Eigen3::Eigen)
# flags for our sources only, so that LAMMPS's own objects keep their compile lines (ccache hits)
set_property(SOURCE ${DEM_SOURCES} TARGET_DIRECTORY lammps APPEND PROPERTY COMPILE_DEFINITIONS DEMC_VERSION="${PROJECT_VERSION}")
# no FMA contraction: the CPU styles and the CUDA kernels evaluate the same law to the same bits
set_property(SOURCE ${DEM_SOURCES} TARGET_DIRECTORY lammps APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)

if(DEM_ENABLE_CUDA)
  # here, in the directory common to lib/gpu_dem and the GPU tests' own kernels (unittest/gpu)
  enable_language(CUDA)
  add_subdirectory(lib/gpu_dem)
  target_link_libraries(lammps PRIVATE gpu_dem)
  set_property(SOURCE ${DEM_SOURCES} TARGET_DIRECTORY lammps APPEND PROPERTY COMPILE_DEFINITIONS DEMC_HAVE_CUDA)
endif()

# Python modules in <build>/python: a copy of LAMMPS's python/lammps with a link to liblammps
# beside it (where the module looks first, so no LD_LIBRARY_PATH is needed), demconcrete, and a
# pyproject.toml so that `pip install <build>/python` puts this lammps module and its library
# into a virtual environment (demconcrete itself: pip install ./python)
set(DEM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
configure_file(cmake/lammps-pyproject.toml.in ${DEM_PYTHON_DIR}/pyproject.toml @ONLY)
add_custom_target(dem-python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${DEM_LAMMPS_TREE}/python/lammps ${DEM_PYTHON_DIR}/lammps
  COMMAND ${CMAKE_COMMAND} -E create_symlink ../../$<TARGET_FILE_NAME:lammps> ${DEM_PYTHON_DIR}/lammps/liblammps.so
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/python/demconcrete ${DEM_PYTHON_DIR}/demconcrete
  COMMENT "Python modules lammps and demconcrete in ${DEM_PYTHON_DIR}")
add_dependencies(dem-python lammps)

# specimen generator (program dem_specimen and library), see tools/specimen/README.md
add_subdirectory(tools/specimen)
set_target_properties(dem_specimen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(DEM_ENABLE_TESTING)
  enable_testing()
  add_subdirectory(unittest)
endif()
