# CLI tests (label cli). They call the commands in process through the stewart_cli library (runCli), except
# test_cli_executable, which runs the real stewart-cli once per command through QProcess.
foreach(suite cli cli_maps cli_commands cli_executable cli_fk cli_dynamics cli_optimize cli_choose)
  stewart_add_test(NAME test_${suite} SOURCES test_${suite}.cpp LIBS Stewart::cli Qt6::Core LABELS cli)
endforeach()
add_dependencies(test_cli_executable stewart-cli)
target_link_libraries(test_cli_optimize PRIVATE stewart_study)
# stewart-cli report: HTML and PDF (PDF through Qt Gui on the offscreen platform; poppler-utils' pdftotext and
# pdftocairo read it back).
if(TARGET stewart_pdf)
  stewart_add_test(NAME test_cli_report SOURCES test_cli_report.cpp LIBS Stewart::cli Qt6::Gui LABELS cli
    ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
# stewart-cli export (docs/exports.md).
stewart_add_test(NAME test_cli_export SOURCES test_cli_export.cpp LIBS Stewart::cli Qt6::Core LABELS cli)
# stewart-cli export --sheet SIDE --pdf: the real executable with no display (poppler's pdfinfo and pdftotext
# read the PDF back).
if(TARGET stewart_pdf)
  stewart_add_test(NAME test_cli_export_pdf SOURCES test_cli_export_pdf.cpp LIBS Stewart::cli Qt6::Core
    LABELS cli)
  add_dependencies(test_cli_export_pdf stewart-cli)
endif()
