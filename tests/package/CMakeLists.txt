# The Debian package (label package): one CPack build, unpacked and run (docs/packaging.md).
add_test(NAME test_package COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(test_package PROPERTIES LABELS package TIMEOUT 600)
