# Google Benchmark target; built, not run by ctest. Run: build/release/tests/benchmarks/stewart-benchmarks
find_package(benchmark REQUIRED)
add_executable(stewart-benchmarks bench_pose_evaluation.cpp bench_maps.cpp bench_forward.cpp bench_dynamics.cpp
  bench_writers.cpp)
target_link_libraries(stewart-benchmarks PRIVATE Stewart::core benchmark::benchmark)
stewart_set_warnings(stewart-benchmarks)

# The GUI's heat-map latency (docs/heatmap.md); offscreen Qt, no X server needed. Built, not run by ctest:
#   build/release/tests/benchmarks/stewart-gui-benchmarks
if(STEWART_BUILD_GUI)
  add_executable(stewart-gui-benchmarks bench_heatmap.cpp bench_autosave.cpp)
  target_link_libraries(stewart-gui-benchmarks PRIVATE stewart_gui_test_support benchmark::benchmark)
  target_compile_definitions(stewart-gui-benchmarks PRIVATE STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  stewart_set_warnings(stewart-gui-benchmarks)
endif()
