# stewart_widgets: Qt widgets, VTK scenes and the document/undo model over stewart_core. No computation that
# belongs in the core. Each folder adds its own sources from its CMakeLists.txt:
#   render/   — VTK scene of plates and legs, the Qt6 OpenGL bridge widget, the off-screen fallback view
#   document/ — the design document, undo commands, file handling
#   panels/   — parameter, pose and readout panels (driven by the core's parameter table)
#   window/   — the main window
#   heatmap/  — workspace heat-map view
#   jobs/     — the background-job runner (one worker thread, coalesced requests, delivery on the GUI thread)
#   workspace/ — the constant-orientation workspace in the 3D view (computed off the GUI thread)
#   dynamics/ — the Dynamics dock: simulated run, modes, frequency response, tuning (Qt Charts)
#   optimise/ — the Optimise geometry dialog over the core's general optimiser (Qt Charts)
#   components/ — the Components dock: catalogue entries, their verdicts, choosing one (catalogue layer)
#   actions/  — the main window's menu actions, one small reaction class each (window only assembles them)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingUI InteractionStyle
  FiltersSources FiltersCore FiltersGeneral RenderingAnnotation RenderingFreeType IOImage)
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS GLX)

add_library(stewart_widgets STATIC)
add_library(Stewart::widgets ALIAS stewart_widgets)
set_target_properties(stewart_widgets PROPERTIES AUTOMOC ON AUTORCC ON AUTOUIC OFF)
target_include_directories(stewart_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stewart_widgets
  PUBLIC Stewart::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE ${VTK_LIBRARIES} X11::X11 OpenGL::GLX)
stewart_set_warnings(stewart_widgets)
foreach(part jobs render document panels window heatmap workspace dynamics optimise components actions)
  add_subdirectory(${part})
endforeach()
vtk_module_autoinit(TARGETS stewart_widgets MODULES ${VTK_LIBRARIES})
# The PDF writers are a library of their own (pdf/, Qt Gui and Qt Svg), which stewart-cli links too.
target_link_libraries(stewart_widgets PUBLIC Stewart::pdf)
