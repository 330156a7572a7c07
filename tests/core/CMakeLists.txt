# Core tests: one QtTest source per core module (label: core).
foreach(module design kinematics jacobian forward study sizing design_io parameters map workspace workspace_grid dexterity
       dynamics dynamics_control optimisation report catalogue catalogue_ranking joint_angle result_specs ticks)
  stewart_add_test(NAME test_${module} SOURCES test_${module}.cpp LIBS Stewart::core stewart_test_support
    LABELS core)
endforeach()
# test_forward's IK→FK round trips: 50 000 in a normal build; the sanitizer presets lower it (50 000 under
# ASan would exceed QtTest's five-minute limit per test function).
set(STEWART_FORWARD_ROUND_TRIPS 50000 CACHE STRING "IK-to-FK round trips of test_forward (a multiple of 1000)")
target_compile_definitions(test_forward PRIVATE STEWART_FORWARD_ROUND_TRIPS=${STEWART_FORWARD_ROUND_TRIPS}L)

# The suites that check the core against the design study's closed forms (tests/support/study).
foreach(module design study sizing optimisation)
  target_link_libraries(test_${module} PRIVATE stewart_study)
endforeach()

# The suites that count heap allocations get the counting operator new (once each).
foreach(module jacobian forward map)
  target_link_libraries(test_${module} PRIVATE stewart_allocation_counter)
endforeach()

# The layer graphs (docs/architecture.md) checked on every #include: of the core (test_layers), and of the
# libraries, the GUI's parts and the programs (test_layers_widgets). Both read sources only.
stewart_add_test(NAME test_layers SOURCES test_layers.cpp LIBS Qt6::Core stewart_layer_rules LABELS core)
stewart_add_test(NAME test_layers_widgets SOURCES test_layers_widgets.cpp LIBS Qt6::Core stewart_layer_rules
  LABELS core)
string(REPLACE ";" "," _layers "${STEWART_CORE_LAYERS}")
target_compile_definitions(test_layers PRIVATE STEWART_CORE_LAYERS="${_layers}")

# The core alone, without Qt or VTK, installed and used through find_package(StewartCore) (docs/architecture.md).
add_test(NAME test_core_package COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(test_core_package PROPERTIES LABELS core TIMEOUT 900)

# Exports: STL/OBJ meshes and plate sheets parsed back (docs/exports.md).
stewart_add_test(NAME test_exports SOURCES test_exports.cpp LIBS Stewart::core stewart_test_support LABELS core)
