# stewart_report_pdf — the design report as PDF (QPdfWriter + QPainter over the core's report model). Qt Gui
# only: stewart-cli links it for `report --pdf` without depending on Qt Widgets or VTK.
add_library(stewart_report_pdf STATIC report_pdf.cpp include/stewart/report_pdf/report_pdf.h)
target_include_directories(stewart_report_pdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stewart_report_pdf PUBLIC Stewart::core PRIVATE Qt6::Core Qt6::Gui)
stewart_set_warnings(stewart_report_pdf)
