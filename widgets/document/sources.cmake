# widgets/document: the design document, its undo commands and file handling.
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/design_document.cpp
  ${CMAKE_CURRENT_LIST_DIR}/undo_commands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/undo_commands.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/design_document.h)
# The source tree's example designs, found when running from the build tree.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/design_document.cpp PROPERTIES
  COMPILE_DEFINITIONS "STEWART_SHIPPED_DESIGNS_DIR=\"${PROJECT_SOURCE_DIR}/resources/designs\"")
