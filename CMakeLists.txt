cmake_minimum_required(VERSION 3.25)
# C is required: Debian's VTK config pulls VTK::mpi -> MPI::MPI_C (docs/qt6-vtk.md).
project(StewartDesigner VERSION 0.1.0 DESCRIPTION "Design and analysis of Stewart platforms" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The core and stewart-cli need neither Qt nor VTK: -DSTEWART_BUILD_GUI=OFF -DSTEWART_BUILD_TESTS=OFF builds just
# those (and `cmake --install` makes find_package(StewartCore) work for other programs).
option(STEWART_BUILD_GUI "Build the Qt6 widgets library and the stewart-designer application" ON)
option(STEWART_BUILD_TESTS "Build the QtTest suite (needs Qt6 Test)" ON)
option(STEWART_BUILD_BENCHMARKS "Build the Google Benchmark targets (not run by ctest)" ON)
# The fuzz targets of tests/fuzz as libFuzzer binaries (clang; the `fuzz` preset). Without it they are built
# as replayers of their stored inputs, part of the test suite.
option(STEWART_BUILD_FUZZERS "Build tests/fuzz with libFuzzer (needs clang)" OFF)
# The Python module stewart_designer (python/, docs/python.md): on by default where pybind11 and the Python 3
# headers are found (Debian: pybind11-dev, python3-dev); Debian's /usr/bin/python3 unless Python3_EXECUTABLE
# names another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG)
endif()
# Not under a sanitizer (the asan, tsan and fuzz presets): an instrumented extension module cannot be loaded
# by Debian's uninstrumented python3.
if(Python3_FOUND AND pybind11_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  option(STEWART_PYTHON "Build the Python module stewart_designer (pybind11)" ON)
else()
  option(STEWART_PYTHON "Build the Python module stewart_designer (pybind11)" OFF)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(StewartWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(core)
if(STEWART_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Svg Charts)
  add_subdirectory(pdf)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(STEWART_PYTHON)
  add_subdirectory(python)
endif()

if(STEWART_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
  enable_testing()
  add_subdirectory(tests)
elseif(STEWART_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

add_subdirectory(installer)
