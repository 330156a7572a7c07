# stewart_core: all computation. Qt-free: Eigen, NLopt, nlohmann_json and the C++ thread library only. SI units
# inside. One folder per layer, each adding its own sources and headers (docs/architecture.md gives the order:
# a layer uses only the layers before it; tests/core/test_layers checks every #include against it).
find_package(Threads REQUIRED)

add_library(stewart_core)
add_library(Stewart::core ALIAS stewart_core)
set_target_properties(stewart_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON
                                              VERSION ${PROJECT_VERSION})
target_compile_features(stewart_core PUBLIC cxx_std_20)
target_link_libraries(stewart_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt Threads::Threads)
stewart_set_warnings(stewart_core)

set(STEWART_CORE_LAYERS support model kinematics statics workspace io dynamics control catalogue optimisation report CACHE INTERNAL
    "The core's layers, lowest first (docs/architecture.md)")
foreach(layer IN LISTS STEWART_CORE_LAYERS)
  add_subdirectory(src/${layer})
endforeach()

# find_package(StewartCore) for other programs: the exported target Stewart::core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS stewart_core EXPORT StewartCoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILE_SET generated DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/StewartCore)
install(EXPORT StewartCoreTargets NAMESPACE Stewart:: DESTINATION ${_config_dir})
configure_package_config_file(StewartCoreConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/StewartCoreConfig.cmake
  INSTALL_DESTINATION ${_config_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/StewartCoreConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/StewartCoreConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/StewartCoreConfigVersion.cmake DESTINATION ${_config_dir})
