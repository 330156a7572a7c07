# widgets/dynamics: the Dynamics dock (simulated run, modes, frequency response, tuning) over the core's
# dynamics and control layers, computed with the job runner, plotted with Qt Charts.
target_sources(stewart_widgets PRIVATE
  dynamics_panel.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics_panel.h
  plot_decimation.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/plot_decimation.h)
target_link_libraries(stewart_widgets PUBLIC Qt6::Charts PRIVATE Qt6::Svg)
