cmake_minimum_required(VERSION 3.16)
project(ctopprm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(CTOPPRM_BUILD_TESTS "Build the gtest suite" ON)
option(CTOPPRM_BUILD_CLI "Build the ctopprm command line" ON)
option(CTOPPRM_BUILD_BENCHMARKS "Build the benchmarks (needs the command line's libraries)" ON)
option(CTOPPRM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CTOPPRM_FUZZ "Build only the libraries and the libFuzzer targets (clang; implies the sanitizers)" OFF)

if(CTOPPRM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CTOPPRM_FUZZ needs clang++ (libFuzzer): configure with CXX=clang++")
  endif()
  set(CTOPPRM_SANITIZE ON)
  set(CTOPPRM_BUILD_TESTS OFF)
  set(CTOPPRM_BUILD_CLI OFF)
  set(CTOPPRM_BUILD_BENCHMARKS OFF)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(CTOPPRM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CTopPRMDependencies)
# Header-only and used inside the library alone (src/pipeline/RandomSource.h).
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
if(CTOPPRM_BUILD_CLI)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

set(warnings -Wall -Wextra -Wpedantic -Wshadow)
# The shared libraries call their own functions directly and may inline
# them: without it every such call goes through the PLT, in case another
# library replaces the function (one percent of a solve; docs/benchmarks.md,
# "Session 27").
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition CTOPPRM_HAS_NO_SEMANTIC_INTERPOSITION)
set(library_options ${warnings})
if(CTOPPRM_HAS_NO_SEMANTIC_INTERPOSITION)
  list(APPEND library_options -fno-semantic-interposition)
endif()

# The planners: OMPL, Boost.Graph and Eigen only.
add_library(ctopprm
  # the public API: the planners' base, settings, statistics and registry
  src/MultiPathPlanner.cpp
  src/RawPaths.cpp
  src/PlannerSettings.cpp
  src/PlannerRegistry.cpp
  src/PlannerDataProperties.cpp
  src/CTopPRM.cpp
  src/CTopPRMSettings.cpp
  # the stages every planner shares: sampling, roadmap, search, filtering
  src/pipeline/RandomSource.cpp
  src/pipeline/SeededSampler.cpp
  src/pipeline/NeighbourIndex.cpp
  src/pipeline/PointGrid.cpp
  src/pipeline/Roadmap.cpp
  src/pipeline/PathGraph.cpp
  src/pipeline/PathSampling.cpp
  src/pipeline/StatePool.cpp
  src/pipeline/StateArena.cpp
  src/pipeline/SharedStatePaths.cpp
  src/pipeline/PrefixTree.cpp
  src/pipeline/PathShortening.cpp
  src/pipeline/Deformation.cpp
  src/pipeline/PathFiltering.cpp
  # CTopPRM's own stages
  src/clustering/Clustering.cpp
  src/clustering/CentroidSelection.cpp
  src/clustering/ConnectionPaths.cpp
  src/clustering/ClusterGraph.cpp
  # the paper's comparison methods
  src/comparison/BlockingSpheresPRM.cpp
  src/comparison/BlockingSpheres.cpp
  src/comparison/VisibilityRoadmapPlanner.cpp
  src/comparison/VisibilityGraph.cpp
  src/comparison/VisibilityRules.cpp
  src/comparison/RaptorTopoPRM.cpp
  src/comparison/PathDeformationPRM.cpp)
add_library(ctopprm::ctopprm ALIAS ctopprm)
target_include_directories(ctopprm
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PCG_INCLUDE_DIR})
target_link_libraries(ctopprm PUBLIC ompl::ompl Eigen3::Eigen PRIVATE Boost::graph nanoflann::nanoflann)
target_compile_options(ctopprm PRIVATE ${library_options})
set_target_properties(ctopprm PROPERTIES EXPORT_NAME ctopprm POSITION_INDEPENDENT_CODE ON)

# Scenes, the FCL collision model and path labelling.
add_library(ctopprm_scene
  src/scene/Scene.cpp
  src/scene/SceneError.cpp
  src/scene/SceneLoader.cpp
  src/scene/WallDecomposition.cpp
  src/scene/MeshLoader.cpp
  src/scene/CollisionWorld.cpp
  src/scene/SceneValidityChecker.cpp
  src/scene/SweptSphereMotionValidator.cpp
  src/scene/ResolutionMotionValidator.cpp
  src/scene/GateLabeller.cpp
  src/scene/LossFunnel.cpp
  src/scene/AabbTree.cpp
  src/scene/UniformGrid.cpp
  src/scene/PrimitiveDistance.cpp
  src/scene/HullDistance.cpp
  src/scene/StateHull.cpp
  src/scene/PrimitiveWorld.cpp
  src/scene/SceneSetup.cpp)
add_library(ctopprm::scene ALIAS ctopprm_scene)
target_include_directories(ctopprm_scene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ctopprm_scene PUBLIC ctopprm fcl PRIVATE yaml-cpp assimp::assimp)
target_compile_options(ctopprm_scene PRIVATE ${library_options})
set_target_properties(ctopprm_scene PROPERTIES EXPORT_NAME scene POSITION_INDEPENDENT_CODE ON)

if(CTOPPRM_BUILD_CLI)
  add_library(ctopprm_cli_core STATIC
    src/cli/PlanCommand.cpp
    src/cli/CheckCommand.cpp
    src/cli/SvgWriter.cpp
    src/cli/HtmlWriter.cpp
    src/cli/RoadmapOverlay.cpp
    src/cli/JsonWriter.cpp
    src/cli/AtomicFile.cpp)
  target_include_directories(ctopprm_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(ctopprm_cli_core PUBLIC ctopprm_scene nlohmann_json::nlohmann_json CLI11::CLI11)
  target_compile_options(ctopprm_cli_core PRIVATE ${warnings})
  # three.js for the --html page, inlined from Debian's libjs-three at run time.
  set(CTOPPRM_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "folder of three.min.js (Debian's libjs-three)")
  target_compile_definitions(ctopprm_cli_core PRIVATE CTOPPRM_THREE_JS_DIR="${CTOPPRM_THREE_JS_DIR}")
  add_executable(ctopprm_cli src/cli/main.cpp)
  target_link_libraries(ctopprm_cli PRIVATE ctopprm_cli_core)
  set_target_properties(ctopprm_cli PROPERTIES OUTPUT_NAME ctopprm)
  install(TARGETS ctopprm_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(TARGETS ctopprm ctopprm_scene EXPORT ctopprmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ctopprm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES cmake/CTopPRMDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctopprm)
install(EXPORT ctopprmTargets NAMESPACE ctopprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctopprm)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ctopprmConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ctopprmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctopprm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ctopprmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ctopprmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ctopprmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctopprm)

if(CTOPPRM_BUILD_BENCHMARKS AND CTOPPRM_BUILD_CLI)
  add_subdirectory(benchmarks)
endif()

if(CTOPPRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# The scene and mesh loaders under libFuzzer (docs/architecture.md, "Fuzzing").
if(CTOPPRM_FUZZ)
  add_executable(ctopprm_fuzz_scene test/fuzz/SceneLoaderFuzz.cpp)
  target_link_libraries(ctopprm_fuzz_scene PRIVATE ctopprm_scene)
  target_link_options(ctopprm_fuzz_scene PRIVATE -fsanitize=fuzzer)
  add_executable(ctopprm_fuzz_mesh test/fuzz/MeshLoaderFuzz.cpp)
  target_link_libraries(ctopprm_fuzz_mesh PRIVATE ctopprm_scene)
  target_link_options(ctopprm_fuzz_mesh PRIVATE -fsanitize=fuzzer)
endif()
