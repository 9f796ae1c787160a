# Tests of the specimen generator (tools/specimen). Label: unit.
include(GoogleTest)
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()

add_executable(test_specimen
  test_packing.cpp test_containers.cpp test_rebar.cpp test_links.cpp test_output.cpp
  test_cli.cpp test_distribution.cpp test_cellgrid.cpp)
target_link_libraries(test_specimen PRIVATE dem_specimen_lib GTest::gtest_main)
target_compile_features(test_specimen PRIVATE cxx_std_17)
gtest_discover_tests(test_specimen
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)
