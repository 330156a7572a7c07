# widgets/render: the VTK scene of plates and legs and the three ways to show it (docs/rendering.md).
# The public header is listed so AUTOMOC sees PlatformView's Q_OBJECT.
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../include/stewart/widgets/platform_view.h
  ${CMAKE_CURRENT_LIST_DIR}/platform_scene.h
  ${CMAKE_CURRENT_LIST_DIR}/platform_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_actors.h
  ${CMAKE_CURRENT_LIST_DIR}/workspace_actors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_interactor_style.h
  ${CMAKE_CURRENT_LIST_DIR}/scene_interactor_style.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_gl_interop.h
  ${CMAKE_CURRENT_LIST_DIR}/vtk_gl_interop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/interactor_adapter.h
  ${CMAKE_CURRENT_LIST_DIR}/interactor_adapter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_bridge_widget.h
  ${CMAKE_CURRENT_LIST_DIR}/vtk_bridge_widget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_view.h
  ${CMAKE_CURRENT_LIST_DIR}/scene_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/interactive_view.h
  ${CMAKE_CURRENT_LIST_DIR}/interactive_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/offscreen_view.h
  ${CMAKE_CURRENT_LIST_DIR}/offscreen_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unavailable_view.h
  ${CMAKE_CURRENT_LIST_DIR}/unavailable_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/x_display.h
  ${CMAKE_CURRENT_LIST_DIR}/x_display.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_mode.cpp
)
