# ctest script (test_core_package): configure the project with the core and CLI only, with Qt and VTK made
# unfindable, install it into a temporary prefix, then build and run tests/core/package/consumer against it.
# -DSOURCE=<project source> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
foreach(step
    "${CMAKE_COMMAND};-S;${SOURCE};-B;${WORK}/build;-G;Ninja;-DCMAKE_BUILD_TYPE=Release;-DSTEWART_BUILD_GUI=OFF;-DSTEWART_BUILD_TESTS=OFF;-DSTEWART_BUILD_BENCHMARKS=OFF;-DSTEWART_PYTHON=OFF;-DCMAKE_DISABLE_FIND_PACKAGE_Qt6=ON;-DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON;-DCMAKE_DISABLE_FIND_PACKAGE_Qt5=ON"
    "${CMAKE_COMMAND};--build;${WORK}/build;-j;2"
    "${CMAKE_COMMAND};--install;${WORK}/build;--prefix;${WORK}/prefix"
    "${CMAKE_COMMAND};-S;${SOURCE}/tests/core/package;-B;${WORK}/consumer;-G;Ninja;-DCMAKE_PREFIX_PATH=${WORK}/prefix"
    "${CMAKE_COMMAND};--build;${WORK}/consumer"
    "${WORK}/consumer/consumer"
    "${WORK}/prefix/bin/stewart-cli;analyze;${SOURCE}/resources/designs/tabletop-sos.stewart.json")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " shown "${step}")
    message(FATAL_ERROR "test_core_package: '${shown}' failed (${rc})")
  endif()
endforeach()
