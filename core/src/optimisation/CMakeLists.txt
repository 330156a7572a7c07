# core/optimisation — the general geometry optimiser (NLopt): variables from the parameter table and the
# joints, objectives and constraints from every layer below, a global then a local stage. Uses catalogue and
# below. (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  criteria.cpp
  optimisation_json.cpp
  optimiser.cpp
  variables.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/optimisation/criteria.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/optimisation/optimisation_json.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/optimisation/optimiser.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/optimisation/variables.h)
