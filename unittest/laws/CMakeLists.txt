# Law-level unit tests: call the host-and-device interaction laws of lib/demc/include/demc
# directly (no LAMMPS) and check them against analytic results (doc/model.rst).
include(GoogleTest)

add_executable(test_laws
  test_concrete_tension.cpp
  test_concrete_bilinear.cpp
  test_concrete_rate.cpp
  test_concrete_unload_reload.cpp
  test_concrete_shear.cpp
  test_objectivity.cpp
  test_mtl.cpp
  test_contact_law.cpp
  test_energy_bookkeeping.cpp
  test_stiffness_dt.cpp
  test_damping.cpp
  test_macro_micro.cpp
  test_det_math.cpp
  test_steel_link.cpp
  test_interface_link.cpp
  test_contact_grid.cpp)
target_include_directories(test_laws PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(test_laws PRIVATE cxx_std_17)
# same arithmetic as the CPU styles and the CUDA kernels: no FMA contraction
target_compile_options(test_laws PRIVATE -ffp-contract=off)
target_link_libraries(test_laws PRIVATE demc GTest::gtest_main)
gtest_discover_tests(test_laws PROPERTIES LABELS unit)
