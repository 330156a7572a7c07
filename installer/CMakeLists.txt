# Packaging: desktop entry, icon and example designs. (The Debian package comes with a later issue.)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/designs/ DESTINATION share/stewart-designer/designs
        FILES_MATCHING PATTERN "*.stewart.json")
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/stewart-designer.desktop DESTINATION share/applications)
# The component catalogues (docs/catalogue.md), found at <prefix>/share/stewart-designer/catalogue.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/catalogue/ DESTINATION share/stewart-designer/catalogue
        FILES_MATCHING PATTERN "*.json")
