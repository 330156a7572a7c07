# CLI tests of map, workspace and dexterity (docs/workspace.md): the real stewart-cli through QProcess.
stewart_add_test(NAME test_cli_maps SOURCES test_cli_maps.cpp LIBS Stewart::core Qt6::Core LABELS cli)
add_dependencies(test_cli_maps stewart-cli)
