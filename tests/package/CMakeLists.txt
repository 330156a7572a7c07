# The Debian package (label package): one CPack build, unpacked and run (docs/packaging.md).
add_test(NAME test_package COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(test_package PROPERTIES LABELS package TIMEOUT 600)
# The hardened package build's flags and strip (installer/bootstrap.sh package; docs/packaging.md).
add_test(NAME test_package_flags COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_flags_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(test_package_flags PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 120)
