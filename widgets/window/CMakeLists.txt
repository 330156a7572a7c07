# widgets/window: the main window, the prompter (every question asked of the user), the program's command line
# and its measurement mode.
target_sources(stewart_widgets PRIVATE
  application.cpp
  docks.cpp
  docks.h
  export_files.cpp
  help.cpp
  help.qrc
  main_window.cpp
  measurement.cpp
  measurement.h
  prompter.cpp
  report_export.cpp
  view_sync.cpp
  view_sync.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/application.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/export_files.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/help.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/main_window.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/prompter.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/report_export.h
  ${PROJECT_SOURCE_DIR}/resources/icons/stewart_icons.qrc)
