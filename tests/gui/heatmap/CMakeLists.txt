# tests/gui/heatmap: the workspace heat map (controller, view, panel) under Qt's offscreen platform. Its
# latency is measured by the benchmark stewart-gui-benchmarks (tests/benchmarks), not here.
stewart_add_test(NAME test_heatmap SOURCES test_heatmap.cpp
  LIBS stewart_gui_test_support Qt6::Svg LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen STEWART_RENDER_MODE=unavailable)
