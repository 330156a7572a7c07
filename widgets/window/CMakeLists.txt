# widgets/window: the main window (it assembles the docks and the reactions), the program's command line and
# its measurement mode.
target_sources(stewart_widgets PRIVATE
  application.cpp
  docks.cpp
  docks.h
  main_window.cpp
  measurement.cpp
  measurement.h
  view_sync.cpp
  view_sync.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/application.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/window/main_window.h
  ${PROJECT_SOURCE_DIR}/resources/icons/stewart_icons.qrc)
