# GPU tests: built wherever CUDA is compiled in; each test skips (reported as skipped by ctest)
# where no CUDA device is visible.
add_executable(test_gpu_link_law test_gpu_link_law.cpp)
target_link_libraries(test_gpu_link_law PRIVATE gpu_dem GTest::gtest_main)
target_compile_options(test_gpu_link_law PRIVATE -ffp-contract=off)
gtest_discover_tests(test_gpu_link_law PROPERTIES LABELS gpu SKIP_REGULAR_EXPRESSION "SKIPPED"
                     DISCOVERY_TIMEOUT 60)
