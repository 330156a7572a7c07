# core/report — the design report: a document model of sections (each one function of the design), the
# sections themselves and the HTML renderer (docs/report.md). Uses every layer before it. The PDF renderer
# draws the same model with Qt (pdf/, stewart_pdf), outside the core.
target_sources(stewart_core
  PRIVATE
  content_hash.cpp
  format.cpp
  html.cpp
  plot.cpp
  requirement_checks.cpp
  sections.cpp
  section_components.cpp
  section_design.cpp
  section_dynamics.cpp
  section_maps.cpp
  section_merit.cpp
  section_plan.cpp
  section_requirements.cpp
  section_sizing.cpp
  section_workspace.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/content_hash.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/document.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/format.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/html.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/plot.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/requirement_checks.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/report/sections.h)
