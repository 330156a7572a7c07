# widgets/panels: the design, joints, pose (with its leg-length mode) and readout panels (driven by the core's parameter table).
target_sources(stewart_widgets PRIVATE
  analysis_panel.cpp
  design_panel.cpp
  display_units.cpp
  format.cpp
  joints_panel.cpp
  leg_length_panel.cpp
  pose_panel.cpp
  readouts_panel.cpp
  sizing_panel.cpp
  stroke_bar.cpp
  stroke_bar.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/analysis_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/design_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/display_units.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/format.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/joints_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/leg_length_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/pose_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/readouts_panel.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/sizing_panel.h)
# 1-2-5 ticks on the Qt Charts axes (the Dynamics dock's plots, the Optimise dialog's).
target_sources(stewart_widgets PRIVATE chart_ticks.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/chart_ticks.h)
# The size and resolution of a PNG export, shared by the heat map and the Dynamics dock.
target_sources(stewart_widgets PRIVATE png_export.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/png_export.h)
# The wheel scrolls a panel instead of editing an unfocused value on the way (installed once per window), and
# a window or dialog fitted to the available screen, a panel that scrolls vertically and is never cut at the
# right.
target_sources(stewart_widgets PRIVATE screen_fit.cpp vertical_scroll_area.cpp wheel_guard.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/vertical_scroll_area.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/screen_fit.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/panels/wheel_guard.h)
