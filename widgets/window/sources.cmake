# widgets/window: the main window, the prompter (every question asked of the user), the program's command line
# and its measurement mode.
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/application.cpp
  ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/measurement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/measurement.h
  ${CMAKE_CURRENT_LIST_DIR}/prompter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/application.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/main_window.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/prompter.h
  ${PROJECT_SOURCE_DIR}/resources/icons/stewart_icons.qrc)
