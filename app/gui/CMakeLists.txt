# stewart-designer: the Qt6 desktop application. Thin: all GUI logic is in Stewart::widgets.
add_executable(stewart-designer main.cpp)
target_link_libraries(stewart-designer PRIVATE Stewart::widgets)
stewart_set_warnings(stewart-designer)
install(TARGETS stewart-designer RUNTIME DESTINATION bin COMPONENT app)
