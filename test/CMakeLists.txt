find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the planner's stages: internal headers from src/.
add_executable(ctopprm_tests
  CTopPRMSettingsTest.cpp
  SeededSamplerTest.cpp
  RoadmapTest.cpp
  ClusteringTest.cpp
  CentroidSelectionTest.cpp
  DeformationTest.cpp
  PathSearchTest.cpp
  PathShorteningTest.cpp
  PathFilteringTest.cpp
  CTopPRMTest.cpp)
target_include_directories(ctopprm_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctopprm_tests PRIVATE ctopprm Boost::graph GTest::gtest_main)
gtest_discover_tests(ctopprm_tests DISCOVERY_TIMEOUT 60)
