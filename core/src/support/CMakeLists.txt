# core/support — problems and results, the worker pool, quasi-random sampling, numbers as text, the version. Uses nothing else of the core.
# (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  problems.cpp
  sampling.cpp
  worker_pool.cpp
  limits.cpp
  units.cpp
  number_text.cpp
  ticks.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/enum_names.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/problems.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/sampling.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/types.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/units.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/worker_pool.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/limits.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/number_text.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/ticks.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/support/xml.h)
configure_file(${PROJECT_SOURCE_DIR}/core/include/stewart/support/version.h.in
               ${PROJECT_BINARY_DIR}/core/include/stewart/support/version.h @ONLY)
target_sources(stewart_core PUBLIC FILE_SET generated TYPE HEADERS BASE_DIRS ${PROJECT_BINARY_DIR}/core/include
  FILES ${PROJECT_BINARY_DIR}/core/include/stewart/support/version.h)
