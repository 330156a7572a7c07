# tests/gui/heatmap: the workspace heat map (controller, view, panel) under Qt's offscreen platform.
# Included from tests/gui/CMakeLists.txt: include(${CMAKE_CURRENT_SOURCE_DIR}/heatmap/tests.cmake)
stewart_add_test(NAME test_heatmap SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_heatmap.cpp
  LIBS Stewart::widgets LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen STEWART_RENDER_MODE=unavailable)
