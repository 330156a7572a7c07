# The Python module's tests (pytest, docs/python.md), run by ctest like every suite: the module from the build
# tree (PYTHONPATH), stewart-cli as the oracle. Label `python`.
set(python_test_environment
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  STEWART_CLI=$<TARGET_FILE:stewart-cli>
  STEWART_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  PYTHONDONTWRITEBYTECODE=1)
foreach(suite module design threads sweep docs)
  add_test(NAME test_python_${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(test_python_${suite} PROPERTIES
    ENVIRONMENT "${python_test_environment}" LABELS python TIMEOUT 600)
endforeach()
