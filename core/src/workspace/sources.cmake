# Workspace module: condition-number maps, the reachable workspace, dexterity (docs/workspace.md).
find_package(Threads REQUIRED)
target_sources(stewart_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/boundary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cell.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dexterity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/interference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/parallel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reachable.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampler.h
  ${CMAKE_CURRENT_LIST_DIR}/sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampling.cpp
)
target_link_libraries(stewart_core PRIVATE Threads::Threads)
