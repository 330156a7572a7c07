# core/catalogue — the component catalogues (resources/catalogue/*.json, docs/catalogue.md), the verdicts of
# every entry on a design, their ranking and advice, and writing a chosen entry into it. Uses control and below (in practice statics,
# kinematics, dynamics and model). (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  catalogue.cpp
  catalogue_json.cpp
  choose.cpp
  plate.cpp
  quantity_units.cpp
  ranking.cpp
  verdicts.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/catalogue.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/catalogue_json.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/choose.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/plate.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/quantity_units.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/ranking.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/catalogue/verdicts.h)
# The source tree's catalogue, found when running from the build tree (installed: share/stewart-designer).
set_source_files_properties(catalogue.cpp TARGET_DIRECTORY stewart_core PROPERTIES
  COMPILE_DEFINITIONS "STEWART_SHIPPED_CATALOGUE_DIR=\"${PROJECT_SOURCE_DIR}/resources/catalogue\"")
