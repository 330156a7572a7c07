# widgets/heatmap: the workspace heat-map view (controller on a worker thread, plot, panel) over the core's
# progressive computeMap (stewart/workspace/map.h).
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/colormap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/controller.cpp
  ${CMAKE_CURRENT_LIST_DIR}/labels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/heatmap_colormap.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/heatmap_controller.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/heatmap_labels.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/heatmap_panel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/heatmap_view.h)
