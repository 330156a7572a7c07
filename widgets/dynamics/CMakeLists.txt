# widgets/dynamics: the Dynamics dock (simulated run, modes, frequency response, tuning) over the core's
# dynamics and control layers: the controller (jobs, staleness, results), the request rows, the plots and
# their export, the summary, the replay, and the panel that assembles them.
target_sources(stewart_widgets PRIVATE
  dynamics_controller.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_controller.h
  dynamics_panel.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_panel.h
  dynamics_plots.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_plots.h
  dynamics_reference_form.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_reference_form.h
  dynamics_replay.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_replay.h
  dynamics_summary.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/dynamics_summary.h
  plot_decimation.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/dynamics/plot_decimation.h)
target_link_libraries(stewart_widgets PUBLIC Qt6::Charts PRIVATE Qt6::Svg)
