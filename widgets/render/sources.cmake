# widgets/render: the VTK scene of plates and legs and the three ways to show it (docs/rendering.md).
# The public header is listed so AUTOMOC sees PlatformView's Q_OBJECT.
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../include/stewart/widgets/platform_view.h
  ${CMAKE_CURRENT_LIST_DIR}/render_mode.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unavailable_view.h
  ${CMAKE_CURRENT_LIST_DIR}/unavailable_view.cpp
)
