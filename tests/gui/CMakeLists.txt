# tests/gui: the GUI logic under Qt's offscreen platform (QtTest, no modal dialog: a scripted Prompter answers;
# shared helpers in tests/support, stewart_gui_test_support). Tests that do not need 3D set
# STEWART_RENDER_MODE=unavailable. test_gui_screenshot starts the real binary; its 3D check needs an X server,
# so run ctest inside one `xvfb-run -a` (it skips that check without DISPLAY).
set(_gui_env QT_QPA_PLATFORM=offscreen STEWART_RENDER_MODE=unavailable)
stewart_add_test(NAME test_gui_document SOURCES test_design_document.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
stewart_add_test(NAME test_gui_panels SOURCES test_panels.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# The pose panel's leg-length mode (forward kinematics, assembly modes).
stewart_add_test(NAME test_gui_leg_lengths SOURCES test_leg_lengths.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# The Dynamics dock (simulated run, modes, Bode plot, tuning).
stewart_add_test(NAME test_gui_dynamics SOURCES test_dynamics_panel.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# It reads the 3D scene behind the main window's view (widgets/render's headers; off-screen under xvfb-run).
target_include_directories(test_gui_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/widgets/render)
stewart_add_test(NAME test_gui_main_window SOURCES test_main_window.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# The document's file life (open, save, revert, recent files, the file on disk) without a main window.
stewart_add_test(NAME test_gui_file_controller SOURCES test_file_controller.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# The main window's reactions (widgets/actions), each alone.
stewart_add_test(NAME test_gui_reactions SOURCES test_reactions.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# Autosave and recovery, the file watched on disk, saves that cannot be made (widgets/document/autosave.cpp).
stewart_add_test(NAME test_gui_autosave SOURCES test_autosave.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# Thousands of random user actions with the invariants checked after each; reports the memory growth.
stewart_add_test(NAME test_gui_stress SOURCES test_stress.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
stewart_add_test(NAME test_gui_screenshot SOURCES test_screenshot.cpp
  LIBS stewart_gui_test_support LABELS gui)
add_dependencies(test_gui_screenshot stewart-designer)
add_subdirectory(heatmap)
stewart_add_test(NAME test_gui_workspace_shape SOURCES test_workspace_shape.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# The background-job runner (widgets/jobs).
stewart_add_test(NAME test_job_runner SOURCES test_job_runner.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
# The Optimise geometry dialog (widgets/optimise).
stewart_add_test(NAME test_gui_optimise SOURCES test_optimise.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# File > Export report: HTML and PDF of the window's design, off the GUI thread (pdftotext reads the PDF).
stewart_add_test(NAME test_gui_report_export SOURCES test_report_export.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# File > Export: the platform's mesh and the plate sheets (PDF at 1:1) from the GUI.
stewart_add_test(NAME test_gui_exports SOURCES test_exports_gui.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen STEWART_RENDER_MODE=unavailable)
# The Components dock (catalogue verdicts, choosing an entry).
stewart_add_test(NAME test_gui_components SOURCES test_components_panel.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT ${_gui_env})
# test_gui_dynamics compares the Dynamics dock's trajectory CSV with the one stewart-cli writes;
# test_gui_leg_lengths the assembly modes' order with `stewart-cli fk --all`.
add_dependencies(test_gui_dynamics stewart-cli)
add_dependencies(test_gui_leg_lengths stewart-cli)
# On a 1280 × 720 screen (its own offscreen configuration): the window and its dialogs fit it; the wheel
# scrolls the docks and edits only a focused field.
stewart_add_test(NAME test_gui_window_fit SOURCES test_window_fit.cpp
  LIBS stewart_gui_test_support LABELS gui)
# The 3D view behind a file dialog, read back from the X server (skipped without one: run in xvfb-run).
stewart_add_test(NAME test_gui_view_behind_dialog SOURCES test_view_behind_dialog.cpp
  LIBS stewart_gui_test_support LABELS gui ENVIRONMENT QT_QPA_PLATFORM=xcb)
