# core/dynamics — the equation of motion (Newton–Euler about P's origin, optional strut bodies), its
# linearisation and the open-loop modes. Uses io and below (in practice kinematics and model).
# (Layer order and rules: docs/architecture.md.)
target_sources(stewart_core
  PRIVATE
  equation_of_motion.cpp
  modes.cpp
  moving_body.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/dynamics/equation_of_motion.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/dynamics/modes.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/dynamics/moving_body.h)
