# tests/support: what the test suites share instead of copies (headers under include/stewart/test/).
#   stewart_test_support       — seeded random designs and poses, the workspace test designs, the map oracle
#   stewart_study             — the design study's closed forms, its optimum and its Table 1 platform:
#                                independent cross-checks of the core's numerical code, used only by tests
#   stewart_layer_rules        — the layer graphs of docs/architecture.md and the include checks against them
#                                (test_layers, test_layers_widgets)
#   stewart_allocation_counter — OBJECT library: the counting global operator new / malloc; link it only into
#                                the tests that count allocations (one replacement per executable)
#   stewart_gui_test_support   — scripted prompter, temporary settings, show-and-wait, the idle period
add_library(stewart_test_support STATIC
  random_designs.cpp
  include/stewart/test/random_designs.h
  include/stewart/test/map_oracle.h
  include/stewart/test/workspace_designs.h
  include/stewart/test/optimisation_problems.h)
target_include_directories(stewart_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stewart_test_support PUBLIC Stewart::core Qt6::Test)
stewart_set_warnings(stewart_test_support)

add_library(stewart_study STATIC
  study/closed_forms.cpp
  study/optimum.cpp
  study/table1.cpp
  study/include/stewart/study/closed_forms.h
  study/include/stewart/study/optimum.h
  study/include/stewart/study/table1.h)
target_include_directories(stewart_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study/include)
target_link_libraries(stewart_study PUBLIC Stewart::core PRIVATE NLopt::nlopt)
stewart_set_warnings(stewart_study)

add_library(stewart_layer_rules STATIC layer_rules.cpp include/stewart/test/layer_rules.h)
target_include_directories(stewart_layer_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(stewart_layer_rules PUBLIC cxx_std_20)
stewart_set_warnings(stewart_layer_rules)

add_library(stewart_allocation_counter OBJECT allocation_counter.cpp include/stewart/test/allocation_counter.h)
target_include_directories(stewart_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
stewart_set_warnings(stewart_allocation_counter)

if(STEWART_BUILD_GUI)
  add_library(stewart_gui_test_support STATIC gui_support.cpp include/stewart/test/gui_support.h
    include/stewart/test/file_dialog.h)
  target_link_libraries(stewart_gui_test_support PUBLIC stewart_test_support Stewart::widgets Qt6::Test)
  stewart_set_warnings(stewart_gui_test_support)
endif()
