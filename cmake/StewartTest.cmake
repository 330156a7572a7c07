# stewart_add_test(NAME name SOURCES ... LIBS ... LABELS ... [ENVIRONMENT ...])
# One QtTest executable registered with CTest. STEWART_SOURCE_DIR and STEWART_BINARY_DIR are defined so tests can
# find resources/ and the built binaries.
function(stewart_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  # QtTest classes are QObjects: moc must run on the test sources.
  set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${T_NAME} PRIVATE Qt6::Test ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STEWART_BINARY_DIR="${PROJECT_BINARY_DIR}")
  stewart_set_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
  if(T_ENVIRONMENT)
    set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
endfunction()
