# widgets/workspace: the constant-orientation workspace shown in the 3D view, computed off the GUI thread.
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/workspace_display.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/workspace_shape_controller.h
  ${CMAKE_CURRENT_LIST_DIR}/shape_controller.cpp
)
