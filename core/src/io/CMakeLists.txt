# core/io — design files and the JSON/CSV views of results. Uses every layer above.
# (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  analysis_json.cpp
  design_file.cpp
  unknown_keys.cpp
  workspace_json.cpp
  platform_mesh.cpp
  plate_sheet.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/analysis_json.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/design_file.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/unknown_keys.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/workspace_json.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/platform_mesh.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/io/plate_sheet.h)
