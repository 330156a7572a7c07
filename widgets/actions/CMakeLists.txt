# widgets/actions: the main window's menu actions, one small reaction class per action or group of alike
# actions (headers in widgets/include/stewart/widgets/actions), with what they run: the file exports, the
# report export and the built-in help. Below the main window, which only puts them into menus.
target_sources(stewart_widgets PRIVATE
  export_files.cpp
  export_reactions.cpp
  file_reactions.cpp
  help.cpp
  help.qrc
  help_reactions.cpp
  report_export.cpp
  reaction.cpp
  view_reactions.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/export_files.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/export_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/file_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/help.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/help_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/report_export.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/reaction.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/view_reactions.h)
