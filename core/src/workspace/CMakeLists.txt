# core/workspace — reachable sets, condition-number maps, dexterity and GCI. Uses statics and below.
# (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  boundary.cpp
  cell.cpp
  dexterity.cpp
  map.cpp
  margin.cpp
  reachable.cpp
  sampler.cpp
  sampler.h
  local_maximum.cpp
  local_maximum.h
  joint_angle.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/boundary.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/cell.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/dexterity.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/map.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/margin.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/reachable.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/workspace/joint_angle.h)
