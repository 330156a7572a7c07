# core/control — the leg PID, references, the simulated run (Boost.Odeint), the linear closed loop's poles and
# frequency responses, the tuning aid, their JSON views. Uses dynamics and io (its JSON helpers).
# (Layer order and rules: docs/architecture.md.)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(stewart_core PRIVATE $<BUILD_INTERFACE:Boost::headers>)
target_sources(stewart_core
  PRIVATE
  closed_loop.cpp
  control_json.cpp
  pid.cpp
  reference.cpp
  request_limits.cpp
  response.cpp
  simulation.cpp
  tuning.cpp
  trajectory_csv.cpp
  PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/core/include FILES
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/closed_loop.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/control_json.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/pid.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/reference.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/request_limits.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/response.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/simulation.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/tuning.h
    ${PROJECT_SOURCE_DIR}/core/include/stewart/control/trajectory_csv.h)
