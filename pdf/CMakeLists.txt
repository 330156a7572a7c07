# stewart_pdf — PDF through Qt Gui: the design report (QPdfWriter + QPainter over the core's report model) and
# the plate sheets' SVG at 1:1 (QSvgRenderer). Qt Gui and Qt Svg only, no Qt Widgets or VTK: stewart-cli links
# it for `report --pdf` and `export --sheet ... --pdf`, the GUI for File > Export and the report.
add_library(stewart_pdf STATIC
  report_pdf.cpp
  svg_pdf.cpp
  gui_application.cpp
  gui_application.h
  include/stewart/pdf/report_pdf.h
  include/stewart/pdf/svg_pdf.h)
add_library(Stewart::pdf ALIAS stewart_pdf)
target_include_directories(stewart_pdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stewart_pdf PUBLIC Stewart::core PRIVATE Qt6::Core Qt6::Gui Qt6::Svg)
stewart_set_warnings(stewart_pdf)
