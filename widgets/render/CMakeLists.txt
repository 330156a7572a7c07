# widgets/render: the VTK scene of plates and legs and the three ways to show it (docs/rendering.md).
# The public headers are listed so AUTOMOC sees PlatformView's Q_OBJECT; workspace_display.h says how the view
# shows the workspace (the workspace part computes what it shows).
target_sources(stewart_widgets PRIVATE
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/render/platform_view.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/render/workspace_display.h
  platform_scene.h
  scene_style.cpp
  platform_scene.cpp
  workspace_actors.h
  workspace_actors.cpp
  scene_interactor_style.h
  scene_interactor_style.cpp
  vtk_gl_interop.h
  vtk_gl_interop.cpp
  interactor_adapter.h
  interactor_adapter.cpp
  vtk_bridge_widget.h
  vtk_bridge_widget.cpp
  scene_view.h
  scene_view.cpp
  interactive_view.h
  interactive_view.cpp
  offscreen_view.h
  offscreen_view.cpp
  unavailable_view.h
  unavailable_view.cpp
  x_display.h
  x_display.cpp
  render_mode.cpp
)
