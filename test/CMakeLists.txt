find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the planner's stages: internal headers from src/.
add_executable(ctopprm_tests
  PlannerSettingsTest.cpp
  CTopPRMTest.cpp
  MultiPathPlannerTest.cpp
  RawPathsTest.cpp
  pipeline/PeriodicCheckTest.cpp
  pipeline/StatePoolTest.cpp
  pipeline/CheckCountsTest.cpp
  pipeline/SharedStatePathsTest.cpp
  pipeline/StateDistanceTest.cpp
  pipeline/StateBoundsTest.cpp
  pipeline/StateArenaTest.cpp
  pipeline/RandomSourceTest.cpp
  pipeline/SeededSamplerTest.cpp
  pipeline/NeighbourIndexTest.cpp
  pipeline/PointGridTest.cpp
  pipeline/RoadmapTest.cpp
  pipeline/PathGraphTest.cpp
  pipeline/PathSamplingTest.cpp
  pipeline/PrefixTreeTest.cpp
  pipeline/PassSharingTest.cpp
  pipeline/PathShorteningTest.cpp
  pipeline/DeformationTest.cpp
  pipeline/PathFilteringTest.cpp
  pipeline/PlannerDataExportTest.cpp
  clustering/ClusteringTest.cpp
  clustering/CentroidSelectionTest.cpp
  clustering/ConnectionPathsTest.cpp
  clustering/ClusterGraphTest.cpp
  comparison/VisibilityRulesTest.cpp
  comparison/BlockingSpheresTest.cpp)
target_include_directories(ctopprm_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctopprm_tests PRIVATE ctopprm Boost::graph GTest::gtest_main)
gtest_discover_tests(ctopprm_tests DISCOVERY_TIMEOUT 60)

# The scene library, its FCL model and the paper's scenes.
add_executable(ctopprm_scene_tests
  scene/SceneLoaderTest.cpp
  scene/WallDecompositionTest.cpp
  scene/CollisionWorldTest.cpp
  scene/UniformGridTest.cpp
  scene/AabbTreeTest.cpp
  scene/CollisionBackendsTest.cpp
  scene/PrimitiveDistanceTest.cpp
  scene/HullDistanceTest.cpp
  scene/MotionValidatorsTest.cpp
  scene/SceneSetupTest.cpp
  scene/GateLabellerTest.cpp
  scene/LossFunnelTest.cpp
  scene/PaperScenesTest.cpp
  scene/ScenePlanningTest.cpp
  scene/ComparisonPlannersTest.cpp
  scene/ExpectedPathsTest.cpp
  BenchmarkTest.cpp)
target_include_directories(ctopprm_scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ctopprm_scene_tests PRIVATE CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CTOPPRM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ctopprm_scene_tests PRIVATE ctopprm_scene GTest::gtest_main)
gtest_discover_tests(ctopprm_scene_tests DISCOVERY_TIMEOUT 60)

# The command line as a user runs it.
if(CTOPPRM_BUILD_CLI)
  add_executable(ctopprm_cli_tests cli/CommandLineTest.cpp)
  target_compile_definitions(ctopprm_cli_tests PRIVATE
    CTOPPRM_CLI="$<TARGET_FILE:ctopprm_cli>" CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_include_directories(ctopprm_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ctopprm_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  add_dependencies(ctopprm_cli_tests ctopprm_cli)
  gtest_discover_tests(ctopprm_cli_tests DISCOVERY_TIMEOUT 60)

  # The --html page in headless Chromium (skipped where it is not installed).
  find_package(PNG REQUIRED)
  find_program(CTOPPRM_CHROMIUM chromium)
  if(NOT CTOPPRM_CHROMIUM)
    set(CTOPPRM_CHROMIUM "")
  endif()
  add_executable(ctopprm_html_tests cli/HtmlViewTest.cpp)
  target_compile_definitions(ctopprm_html_tests PRIVATE CTOPPRM_CLI="$<TARGET_FILE:ctopprm_cli>"
    CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes" CTOPPRM_CHROMIUM="${CTOPPRM_CHROMIUM}")
  target_include_directories(ctopprm_html_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ctopprm_html_tests PRIVATE nlohmann_json::nlohmann_json PNG::PNG GTest::gtest_main)
  add_dependencies(ctopprm_html_tests ctopprm_cli)
  gtest_discover_tests(ctopprm_html_tests DISCOVERY_TIMEOUT 60)
endif()

# find_package(ctopprm) from an installed copy (not with sanitizers: the
# consumer would need their runtime too).
if(NOT CTOPPRM_SANITIZE)
  add_test(NAME Package.ConsumerBuildsAgainstTheInstalledPackage
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
            ${PROJECT_SOURCE_DIR}/scenes)
  set_tests_properties(Package.ConsumerBuildsAgainstTheInstalledPackage PROPERTIES TIMEOUT 300)
endif()

# Smoke runs of the benchmark tooling, so that it cannot rot.
if(TARGET ctopprm_paper_tables)
  add_test(NAME Benchmarks.PaperTablesSmoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_smoke.sh $<TARGET_FILE:ctopprm_paper_tables>
            $<TARGET_FILE:ctopprm_ompl_benchmark> $<TARGET_FILE:ctopprm_stage_benchmarks>)
  set_tests_properties(Benchmarks.PaperTablesSmoke PROPERTIES TIMEOUT 600)
endif()
