# DEMCONCRETE tests. Labels: unit (GoogleTest), lammps (input scripts through the library or lmp),
# mpi (same inputs on 1, 2 and 4 ranks), python (pytest of the demconcrete package),
# gpu (CUDA device tests; skipped where no device is visible), plugin (the LAMMPS plugin build).
find_package(GTest)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "DEMCONCRETE: GoogleTest not found, and the test suite is on (DEM_ENABLE_TESTING=on). "
    "Install it (Debian: libgtest-dev; elsewhere -DGTest_ROOT=<prefix>), or configure with "
    "-DDEM_ENABLE_TESTING=off to build lmp, liblammps and dem_specimen without the tests.")
endif()
include(GoogleTest)
find_package(Python3 COMPONENTS Interpreter REQUIRED)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/laws/CMakeLists.txt)
  add_subdirectory(laws)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/specimen/CMakeLists.txt AND TARGET dem_specimen_lib)
  add_subdirectory(specimen)
endif()

if(DEM_ENABLE_CUDA)
  add_subdirectory(gpu)
else()
  # visible in every report: GPU tests were not built in this configuration
  add_test(NAME gpu_tests_not_built COMMAND ${CMAKE_COMMAND} -E echo "CUDA not compiled in: GPU tests skipped")
  set_tests_properties(gpu_tests_not_built PROPERTIES LABELS gpu SKIP_REGULAR_EXPRESSION "GPU tests skipped")
endif()

# pytest-driven tests: one ctest per file; MPI runs go through DEM_MPIEXEC (<build>/demc-mpiexec,
# cmake/DemMpiLauncher.cmake; empty in a serial build)
set(DEM_TEST_ENV
  "PYTHONPATH=${DEM_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/pyhelpers"
  "DEMC_LMP=$<TARGET_FILE:lmp>"
  "DEMC_EXAMPLES=${PROJECT_SOURCE_DIR}/examples"
  "DEMC_MPIEXEC=${DEM_MPIEXEC}"
  "DEMC_BUILD=${CMAKE_BINARY_DIR}"
  "DEMC_LAMMPS_TREE=${DEM_LAMMPS_TREE}"
  "OMP_NUM_THREADS=1")
function(dem_add_pytests dir label)
  file(GLOB _files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.py)
  foreach(_f ${_files})
    get_filename_component(_n ${_f} NAME_WE)
    add_test(NAME ${label}_${_n}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${_f}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${label}_${_n} PROPERTIES LABELS ${label} ENVIRONMENT "${DEM_TEST_ENV}"
                         TIMEOUT 1200)
  endforeach()
endfunction()
dem_add_pytests(lammps lammps)
if(BUILD_MPI)
  dem_add_pytests(mpi mpi)
else()
  add_test(NAME mpi_tests_need_mpi COMMAND ${CMAKE_COMMAND} -E echo "serial build: MPI tests skipped")
  set_tests_properties(mpi_tests_need_mpi PROPERTIES LABELS mpi SKIP_REGULAR_EXPRESSION "MPI tests skipped")
endif()
dem_add_pytests(python python)
# the device-resident step against the CPU path (pytest; skipped without a CUDA device)
if(DEM_ENABLE_CUDA)
  file(GLOB _gpu_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/test_*.py)
  foreach(_f ${_gpu_py})
    get_filename_component(_n ${_f} NAME_WE)
    add_test(NAME gpu_${_n} COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -s -p no:cacheprovider ${_f}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(gpu_${_n} PROPERTIES LABELS gpu ENVIRONMENT "${DEM_TEST_ENV}" TIMEOUT 1800
                         SKIP_REGULAR_EXPRESSION "SKIPPED_NO_CUDA_DEVICE")
  endforeach()
endif()
# the LAMMPS plugin (plugin/): the test builds a plain LAMMPS from the same tree without
# DEMCONCRETE and the plugin against it in <build>/plugin-test (tools/build_plugin.sh), then
# compares runs with the full build's lmp (label plugin; SKIPPED_PLUGIN where something is missing)
option(DEM_PLUGIN_TESTS "Test the LAMMPS plugin (builds a plain LAMMPS in <build>/plugin-test)" ON)
# and against the other supported LAMMPS releases: plugin_test_plugin_<release> fetches the
# release (tools/fetch_lammps_source.sh, into DEM_CACHE_DIR), builds a plain LAMMPS of it in
# <build>/plugin-test-<release> and the plugin against it, and compares with this build's lmp
set(_dem_other_releases)
foreach(_rel ${DEM_LAMMPS_RELEASES})
  string(REPLACE " " "" _rel "${_rel}")
  if(NOT _rel STREQUAL DEM_LAMMPS_NAME)
    list(APPEND _dem_other_releases ${_rel})
  endif()
endforeach()
set(DEM_PLUGIN_TEST_RELEASES "${_dem_other_releases}" CACHE STRING
  "Other LAMMPS releases to test the plugin against (fetched; empty: none)")
if(DEM_PLUGIN_TESTS)
  dem_add_pytests(plugin plugin)
  # the longest tests (LAMMPS builds): started first, and given the time of a cold build
  set_tests_properties(plugin_test_plugin PROPERTIES TIMEOUT 3600 COST 10000
                       SKIP_REGULAR_EXPRESSION "SKIPPED_PLUGIN")
  foreach(_rel ${DEM_PLUGIN_TEST_RELEASES})
    if(_rel STREQUAL DEM_LAMMPS_NAME OR NOT _rel IN_LIST _dem_other_releases)
      string(REPLACE ";" " " _others "${_dem_other_releases}")
      message(FATAL_ERROR "DEMCONCRETE: DEM_PLUGIN_TEST_RELEASES has '${_rel}', which is not another "
        "supported LAMMPS release than this build's (${DEM_LAMMPS_NAME}); give some of '${_others}', "
        "or an empty value for none")
    endif()
    add_test(NAME plugin_test_plugin_${_rel}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/plugin/test_plugin.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(plugin_test_plugin_${_rel} PROPERTIES LABELS plugin TIMEOUT 3600 COST 9000
      SKIP_REGULAR_EXPRESSION "SKIPPED_PLUGIN"
      ENVIRONMENT "${DEM_TEST_ENV};DEMC_PLUGIN_LAMMPS_VERSION=${_rel};DEM_CACHE_DIR=${DEM_CACHE_DIR}")
  endforeach()
else()
  add_test(NAME plugin_tests_not_built COMMAND ${CMAKE_COMMAND} -E echo "DEM_PLUGIN_TESTS=off: plugin tests skipped")
  set_tests_properties(plugin_tests_not_built PROPERTIES LABELS plugin SKIP_REGULAR_EXPRESSION "plugin tests skipped")
endif()
# the benchmark harness in its smoke mode (bench/run_bench.py --smoke: a few hundred DEs, ~10 s)
dem_add_pytests(bench lammps)
dem_add_pytests(build unit)
# reported as skipped, not passed, where Sphinx is missing
set_tests_properties(unit_test_docs PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED_NO_SPHINX")
