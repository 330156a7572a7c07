# widgets/actions: the main window's menu actions, one small reaction class per action or group of alike
# actions (headers in widgets/include/stewart/widgets/actions). They sit above document/, panels/ and
# window's export and report helpers, below the main window, which only puts them into menus.
target_sources(stewart_widgets PRIVATE
  export_reactions.cpp
  file_reactions.cpp
  help_reactions.cpp
  reaction.cpp
  view_reactions.cpp
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/export_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/file_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/help_reactions.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/reaction.h
  ${PROJECT_SOURCE_DIR}/widgets/include/stewart/widgets/actions/view_reactions.h)
