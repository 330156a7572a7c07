# widgets/document: the design document, its undo commands, its file (DocumentFileController) and the
# prompter through which it asks the user.
target_sources(stewart_widgets PRIVATE
  autosave.cpp
  design_document.cpp
  file_controller.cpp
  prompter.cpp
  save_file_name.cpp
  undo_commands.cpp
  undo_commands.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/document/autosave.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/document/design_document.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/document/document_file_controller.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/document/prompter.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/document/save_file_name.h)
# The source tree's example designs, found when running from the build tree.
set_source_files_properties(design_document.cpp TARGET_DIRECTORY stewart_widgets PROPERTIES
  COMPILE_DEFINITIONS "STEWART_SHIPPED_DESIGNS_DIR=\"${PROJECT_SOURCE_DIR}/resources/designs\"")
