# widgets/optimise: the "Optimise geometry" dialog over the core's general optimiser (core/optimisation), run
# with the job runner, its best score plotted live with Qt Charts.
target_sources(stewart_widgets PRIVATE
  optimise_dialog.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/optimise/optimise_dialog.h)
target_link_libraries(stewart_widgets PUBLIC Qt6::Charts)
