# QtTest suites under CTest, one source per module, labelled core / cli / gui / render.
include(StewartTest)
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(fuzz)
if(STEWART_PYTHON)
  add_subdirectory(python) # pytest over the module stewart_designer
endif()
if(STEWART_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(render)
endif()
if(STEWART_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(STEWART_BUILD_GUI)
  add_subdirectory(package) # the Debian package needs both executables
endif()
