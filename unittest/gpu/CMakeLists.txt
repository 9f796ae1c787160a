# GPU tests: built wherever CUDA is compiled in; each test skips (reported as skipped by ctest)
# where no CUDA device is visible.
foreach(_t test_gpu_link_law test_gpu_rebar_laws)
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE gpu_dem GTest::gtest_main)
  target_compile_options(${_t} PRIVATE -ffp-contract=off)
  gtest_discover_tests(${_t} PROPERTIES LABELS gpu SKIP_REGULAR_EXPRESSION "SKIPPED"
                       DISCOVERY_TIMEOUT 60)
endforeach()
