# stewart-cli subcommands of the workspace module (docs/workspace.md).
target_sources(stewart-cli PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cmd_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_workspace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_dexterity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampling_options.cpp
)
