# widgets/components: the Components dock — catalogue entries with their verdicts on the design, and
# choosing one into it (the core's catalogue layer, docs/catalogue.md).
target_sources(stewart_widgets PRIVATE
  components_panel.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/components/components_panel.h)
