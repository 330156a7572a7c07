# widgets/heatmap: the workspace heat-map view (controller over the job runner, plot, panel) over the core's
# progressive computeMap (stewart/workspace/map.h).
target_sources(stewart_widgets PRIVATE
  colormap.cpp
  controller.cpp
  labels.cpp
  panel.cpp
  panel_export.cpp
  view.cpp
  view_paint.cpp
  view_support.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/heatmap/colormap.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/heatmap/controller.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/heatmap/labels.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/heatmap/panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/heatmap/view.h)
# The map's SVG export (QSvgGenerator).
target_link_libraries(stewart_widgets PRIVATE Qt6::Svg)
