# CLI tests: run the real stewart-cli through QProcess (label: cli).
stewart_add_test(NAME test_cli SOURCES test_cli.cpp LIBS Stewart::core Qt6::Core LABELS cli)
add_dependencies(test_cli stewart-cli)
include(${CMAKE_CURRENT_SOURCE_DIR}/maps.cmake OPTIONAL)
