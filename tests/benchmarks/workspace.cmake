target_sources(stewart-benchmarks PRIVATE ${CMAKE_CURRENT_LIST_DIR}/bench_maps.cpp)
