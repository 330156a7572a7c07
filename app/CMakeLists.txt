# stewart-cli: the scriptable twin of the GUI. Thin: parsing and printing; the core computes.
add_executable(stewart-cli
  cli/main.cpp
  cli/arguments.cpp
  cli/commands.cpp
  cli/cmd_analyze.cpp
  cli/cmd_size.cpp
)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/more_commands.cmake OPTIONAL)
target_link_libraries(stewart-cli PRIVATE Stewart::core)
stewart_set_warnings(stewart-cli)
install(TARGETS stewart-cli RUNTIME DESTINATION bin)

if(STEWART_BUILD_GUI)
  add_subdirectory(gui)
endif()
