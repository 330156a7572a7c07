# stewart_designer: the core for Python (pybind11), docs/python.md. The module _core links the core alone (no
# Qt, no VTK); the package around it (stewart_designer/*.py, the stubs) is copied beside it so that
# PYTHONPATH=build/<preset>/python imports the build tree, and installed into the system's dist-packages.
pybind11_add_module(stewart_python_core MODULE
  src/module.cpp
  src/convert.cpp
  src/design.cpp
  src/analyses.cpp
  src/map.cpp
  src/optimise.cpp
  src/choose.cpp
)
target_link_libraries(stewart_python_core PRIVATE Stewart::core)
stewart_set_warnings(stewart_python_core)
set(STEWART_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/stewart_designer)
set_target_properties(stewart_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${STEWART_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied at build time (a changed file is copied again).
set(STEWART_PYTHON_FILES
  __init__.py
  __init__.pyi
  _core.pyi
  _errors.py
  _results.py
  sweep.py
  py.typed
)
set(copied)
foreach(file IN LISTS STEWART_PYTHON_FILES)
  add_custom_command(OUTPUT ${STEWART_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/stewart_designer/${file}
            ${STEWART_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stewart_designer/${file})
  list(APPEND copied ${STEWART_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(stewart_python ALL DEPENDS stewart_python_core ${copied})

# Into the dist-packages of Debian's python3 (/usr/lib/python3/dist-packages in the Debian package, component
# app like the programs: installer/package-contents.txt lists the files), with the `stewart-sweep` script.
set(STEWART_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the stewart_designer package is installed, relative to the prefix")
install(TARGETS stewart_python_core LIBRARY DESTINATION ${STEWART_PYTHON_INSTALL_DIR}/stewart_designer
        COMPONENT app)
list(TRANSFORM STEWART_PYTHON_FILES PREPEND stewart_designer/ OUTPUT_VARIABLE sources)
install(FILES ${sources} DESTINATION ${STEWART_PYTHON_INSTALL_DIR}/stewart_designer COMPONENT app)
install(PROGRAMS stewart-sweep DESTINATION bin COMPONENT app)
