# Google Benchmark target; built, not run by ctest. Run: build/release/tests/benchmarks/stewart-benchmarks
find_package(benchmark REQUIRED)
add_executable(stewart-benchmarks bench_pose_evaluation.cpp bench_maps.cpp bench_forward.cpp bench_dynamics.cpp
  bench_optimisation.cpp
  bench_catalogue.cpp
  bench_writers.cpp)
target_link_libraries(stewart-benchmarks PRIVATE Stewart::core stewart_test_support benchmark::benchmark)
# bench_catalogue reads the shipped catalogue from the source tree.
target_compile_definitions(stewart-benchmarks PRIVATE STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stewart_set_warnings(stewart-benchmarks)

# The GUI's heat-map latency (docs/heatmap.md); offscreen Qt, no X server needed. Built, not run by ctest:
#   build/release/tests/benchmarks/stewart-gui-benchmarks
if(STEWART_BUILD_GUI)
  add_executable(stewart-gui-benchmarks bench_heatmap.cpp bench_autosave.cpp)
  target_link_libraries(stewart-gui-benchmarks PRIVATE stewart_gui_test_support benchmark::benchmark)
  target_compile_definitions(stewart-gui-benchmarks PRIVATE STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  stewart_set_warnings(stewart-gui-benchmarks)
endif()

# The design report's time, HTML and PDF (docs/report.md); offscreen Qt Gui, no X server. Built, not run by
# ctest: build/release/tests/benchmarks/stewart-report-benchmarks
if(TARGET stewart_pdf)
  add_executable(stewart-report-benchmarks bench_report.cpp)
  target_link_libraries(stewart-report-benchmarks PRIVATE Stewart::pdf Qt6::Gui benchmark::benchmark)
  target_compile_definitions(stewart-report-benchmarks PRIVATE STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  stewart_set_warnings(stewart-report-benchmarks)
endif()

# The GUI thread's event-loop latency while a simulation runs on the JobRunner (docs/dynamics.md). Built, not
# run by ctest: build/release/tests/benchmarks/stewart-gui-latency-dynamics
if(STEWART_BUILD_GUI)
  add_executable(stewart-gui-latency-dynamics gui_latency_dynamics.cpp)
  target_link_libraries(stewart-gui-latency-dynamics PRIVATE stewart_gui_test_support)
  stewart_set_warnings(stewart-gui-latency-dynamics)
endif()
