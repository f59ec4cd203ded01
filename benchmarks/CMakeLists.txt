# The paper-table benchmark, the OMPL Benchmark program and the stage
# micro-benchmarks (docs/benchmarks.md).
find_package(benchmark REQUIRED)
# Debian's interpreter, which has Debian's python3-matplotlib (not a user's pyenv).
find_program(CTOPPRM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CTOPPRM_PYTHON)
  find_program(CTOPPRM_PYTHON python3 REQUIRED)
endif()

add_executable(ctopprm_paper_tables PaperTables.cpp)
target_compile_definitions(ctopprm_paper_tables PRIVATE
  CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CTOPPRM_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.py" CTOPPRM_PYTHON="${CTOPPRM_PYTHON}")
target_link_libraries(ctopprm_paper_tables PRIVATE ctopprm_cli_core)

add_executable(ctopprm_ompl_benchmark OmplBenchmark.cpp)
target_compile_definitions(ctopprm_ompl_benchmark PRIVATE CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(ctopprm_ompl_benchmark PRIVATE ctopprm_scene CLI11::CLI11)

add_executable(ctopprm_stage_benchmarks StageBenchmarks.cpp)
target_include_directories(ctopprm_stage_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(ctopprm_stage_benchmarks PRIVATE CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CTOPPRM_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds")
target_link_libraries(ctopprm_stage_benchmarks PRIVATE ctopprm_scene Boost::graph benchmark::benchmark)

add_executable(ctopprm_soak Soak.cpp)
target_compile_definitions(ctopprm_soak PRIVATE CTOPPRM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(ctopprm_soak PRIVATE ctopprm_scene CLI11::CLI11)

foreach(target ctopprm_paper_tables ctopprm_ompl_benchmark ctopprm_stage_benchmarks ctopprm_soak)
  target_compile_options(${target} PRIVATE ${warnings})
endforeach()
