# Packaging: what `cmake --install --component app` puts under the prefix, and the CPack DEB configuration
# that makes stewart-designer_<version>_<arch>.deb of it (docs/packaging.md; `installer/bootstrap.sh package`).
# The core's development files (headers, static library, CMake config) are the "Unspecified" component
# and stay out of the package.
set(STEWART_HOMEPAGE "https://stewart-designer.example.org" CACHE STRING
    "Homepage of the AppStream metainfo; its screenshots are HOMEPAGE/images/NAME.png (docs/images)")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/designs/ DESTINATION share/stewart-designer/designs
        COMPONENT app FILES_MATCHING PATTERN "*.stewart.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/catalogue/ DESTINATION share/stewart-designer/catalogue
        COMPONENT app FILES_MATCHING PATTERN "*.json")
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/stewart-designer.desktop DESTINATION share/applications COMPONENT app)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/stewart-designer-mime.xml DESTINATION share/mime/packages
        RENAME stewart-designer.xml COMPONENT app)
configure_file(stewart-designer.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/stewart-designer.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stewart-designer.metainfo.xml DESTINATION share/metainfo COMPONENT app)

# The icon: the scalable SVG and PNGs rendered from it at build time (rsvg-convert, package librsvg2-bin).
set(_icon ${PROJECT_SOURCE_DIR}/resources/icons/stewart-designer.svg)
install(FILES ${_icon} DESTINATION share/icons/hicolor/scalable/apps COMPONENT app)
set(STEWART_ICON_SIZES 16 24 32 48 64 128 256)
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  set(_pngs)
  foreach(size ${STEWART_ICON_SIZES})
    set(_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/stewart-designer.png)
    add_custom_command(OUTPUT ${_png} COMMAND ${CMAKE_COMMAND} -E make_directory icons/${size}x${size}
                       COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${_png} ${_icon} DEPENDS ${_icon}
                       COMMENT "Rendering the ${size}x${size} icon" VERBATIM)
    list(APPEND _pngs ${_png})
    install(FILES ${_png} DESTINATION share/icons/hicolor/${size}x${size}/apps COMPONENT app)
  endforeach()
else()
  message(STATUS "rsvg-convert not found (package librsvg2-bin): the PNG icons are not built")
endif()

# Man pages and the Debian changelog (changelog.gz: a version without a Debian revision is a native
# package), compressed as Debian wants them (gzip -9n: no name, no time stamp).
set(_generated)
set(_pages stewart-cli stewart-designer)
if(STEWART_PYTHON)
  list(APPEND _pages stewart-sweep) # the Python module's shell twin (python/stewart-sweep)
endif()
foreach(page ${_pages})
  set(_gz ${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1.gz)
  add_custom_command(OUTPUT ${_gz} COMMAND ${CMAKE_COMMAND} -E make_directory man
                     COMMAND sh -c "gzip -9nc '${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1' > '${_gz}'"
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1 VERBATIM)
  list(APPEND _generated ${_gz})
  install(FILES ${_gz} DESTINATION share/man/man1 COMPONENT app)
endforeach()
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
set(_changelog_gz ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${_changelog_gz}
                   COMMAND sh -c "gzip -9nc '${CMAKE_CURRENT_BINARY_DIR}/changelog' > '${_changelog_gz}'"
                   DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
list(APPEND _generated ${_changelog_gz})
add_custom_target(stewart_package_files ALL DEPENDS ${_generated} ${_pngs})

set(_doc share/doc/stewart-designer)
install(FILES ${_changelog_gz} ${CMAKE_CURRENT_SOURCE_DIR}/copyright DESTINATION ${_doc} COMPONENT app)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${_doc} COMPONENT app)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${_doc}/docs COMPONENT app)

# CPack: one DEB of the app component. Dependencies come from dpkg-shlibdeps (package dpkg-dev).
execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT _deb_arch)
  set(_deb_arch amd64)
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stewart-designer)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Stewart Designer developers")
set(CPACK_PACKAGE_CONTACT "Stewart Designer developers <stewart-designer@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "design and analysis of Stewart platforms")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL app)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_DEBIAN_PACKAGE_NAME stewart-designer)
set(CPACK_DEBIAN_FILE_NAME stewart-designer_${PROJECT_VERSION}_${_deb_arch}.deb)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${STEWART_HOMEPAGE})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/, docs/python.md) imports NumPy; its sweeps use pandas, Dask and h5py.
if(STEWART_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-pandas, python3-dask, python3-distributed, python3-h5py, python3-tqdm")
endif()
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents these lines and writes an empty one as " .".
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Stewart Designer lays out the six legs of a Stewart platform (hexapod) and
shows the conditioning of its Jacobian over the workspace, the actuator
forces and strokes a requirement needs, the reachable workspace, the
dynamics and the leg controllers. It exports the assembled platform (STL,
OBJ) and manufacturing sheets of the plates (SVG, DXF, PDF).

The package holds the desktop application stewart-designer, the command
line stewart-cli, the Python module stewart_designer with its sweep tool
stewart-sweep, example designs, component catalogues and the manual.")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
