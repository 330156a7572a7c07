# widgets/workspace: the constant-orientation workspace shown in the 3D view, computed off the GUI thread.
target_sources(stewart_widgets PRIVATE
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/workspace/shape_controller.h
  shape_controller.cpp
)
