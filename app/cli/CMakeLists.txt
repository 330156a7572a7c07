# stewart-cli: parsing and printing; the core computes. Every command lives in the stewart_cli library, which
# the executable and the tests link, so the tests run commands in process (runCli in command.h).
# A new command: one cmd_*.cpp here and in the table of commands.cpp (why a table: see there).
add_library(stewart_cli STATIC
  arguments.cpp
  command.cpp
  commands.cpp
  options.cpp
  output.cpp
  cmd_analyze.cpp
  cmd_size.cpp
  cmd_map.cpp
  cmd_workspace.cpp
  cmd_dexterity.cpp
  cmd_fk.cpp
  cmd_simulate.cpp
  cmd_modes.cpp
  cmd_response.cpp
  cmd_tune.cpp
  cmd_optimize.cpp
  cmd_report.cpp
  cmd_export.cpp
  cmd_choose.cpp
  dynamics_output.cpp
)
add_library(Stewart::cli ALIAS stewart_cli)
target_include_directories(stewart_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stewart_cli PUBLIC Stewart::core)
stewart_set_warnings(stewart_cli)
# report --pdf draws through Qt (pdf/, Qt Gui and Qt Svg); a build without Qt writes HTML only.
if(TARGET stewart_pdf)
  target_link_libraries(stewart_cli PRIVATE Stewart::pdf)
  target_compile_definitions(stewart_cli PRIVATE STEWART_CLI_PDF=1)
endif()

add_executable(stewart-cli main.cpp)
target_link_libraries(stewart-cli PRIVATE stewart_cli)
stewart_set_warnings(stewart-cli)
install(TARGETS stewart-cli RUNTIME DESTINATION bin COMPONENT app)
# Where users and scripts have always found it: build/<preset>/app/stewart-cli.
set_target_properties(stewart-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
