# stewart_report_pdf — the design report as PDF (QPdfWriter + QPainter over the core's report model), and the
# plate sheets' SVG as PDF at 1:1 (QSvgRenderer). Qt Gui and Qt Svg only: stewart-cli links it for
# `report --pdf` and `export --sheet ... --pdf` without depending on Qt Widgets or VTK.
add_library(stewart_report_pdf STATIC report_pdf.cpp include/stewart/report_pdf/report_pdf.h)
target_include_directories(stewart_report_pdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stewart_report_pdf PUBLIC Stewart::core PRIVATE Qt6::Core Qt6::Gui)
stewart_set_warnings(stewart_report_pdf)
# The offscreen QGuiApplication both writers need, and the SVG page writer.
target_sources(stewart_report_pdf PRIVATE gui_application.cpp gui_application.h svg_pdf.cpp
  include/stewart/report_pdf/svg_pdf.h)
target_link_libraries(stewart_report_pdf PRIVATE Qt6::Svg)
