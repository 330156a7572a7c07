# widgets/panels: the design, joints, pose and readout panels (driven by the core's parameter table).
target_sources(stewart_widgets PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/design_panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joints_panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/readouts_panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stroke_bar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stroke_bar.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/design_panel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/format.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/joints_panel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/pose_panel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/stewart/widgets/readouts_panel.h)
