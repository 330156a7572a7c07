# stewart_core: all computation. Qt-free: Eigen, NLopt and nlohmann_json only. SI units inside.
add_library(stewart_core
  src/analysis_json.cpp
  src/conditioning.cpp
  src/design.cpp
  src/design_io.cpp
  src/diagnostics.cpp
  src/jacobian.cpp
  src/kinematics.cpp
  src/optimum.cpp
  src/parameters.cpp
  src/pose.cpp
  src/sizing.cpp
  src/study.cpp
)
add_library(Stewart::core ALIAS stewart_core)
target_include_directories(stewart_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(stewart_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt)
target_compile_features(stewart_core PUBLIC cxx_std_20)
stewart_set_warnings(stewart_core)
set_target_properties(stewart_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Further core modules add their sources from their own lists (one folder per module).
include(${CMAKE_CURRENT_SOURCE_DIR}/src/workspace/sources.cmake OPTIONAL)
