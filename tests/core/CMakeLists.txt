# Core tests: one QtTest source per core module (label: core).
foreach(module design kinematics jacobian study sizing design_io parameters)
  stewart_add_test(NAME test_${module} SOURCES test_${module}.cpp LIBS Stewart::core LABELS core)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/workspace.cmake OPTIONAL)
