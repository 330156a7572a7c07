# CLI tests (label cli). They call the commands in process through the stewart_cli library (runCli), except
# test_cli_executable, which runs the real stewart-cli once per command through QProcess.
foreach(suite cli cli_maps cli_commands cli_executable cli_fk cli_dynamics cli_choose)
  stewart_add_test(NAME test_${suite} SOURCES test_${suite}.cpp LIBS Stewart::cli Qt6::Core LABELS cli)
endforeach()
add_dependencies(test_cli_executable stewart-cli)
