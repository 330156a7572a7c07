# test_package: build the DEB with CPack from the build tree, unpack it with dpkg-deb -x into a temporary
# root, run the unpacked stewart-cli on the unpacked example design, and compare the package's files with
# installer/package-contents.txt; then check that the unpacked programs find their data in the unpacked
# share folder (the GUI's start design, an example opened by path, the CLI's catalogue). Arguments: SOURCE (source tree), BUILD (build tree), WORK (scratch folder).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(cpack --config ${BUILD}/CPackConfig.cmake -B ${WORK}/out)
file(GLOB deb ${WORK}/out/stewart-designer_*_*.deb)
list(LENGTH deb n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one stewart-designer_<version>_<arch>.deb in ${WORK}/out, found: ${deb}")
endif()
file(READ ${BUILD}/core/include/stewart/support/version.h version_h)
string(REGEX MATCH "kVersion = \"([^\"]+)\"" _ "${version_h}")
set(version ${CMAKE_MATCH_1})
get_filename_component(deb_name ${deb} NAME)
if(NOT deb_name MATCHES "^stewart-designer_${version}_[a-z0-9]+\\.deb$")
  message(FATAL_ERROR "package named ${deb_name}, expected stewart-designer_${version}_<arch>.deb")
endif()

# Control fields: shlibdeps filled Depends with the Qt and VTK libraries.
run(dpkg-deb -f ${deb} Package Depends)
if(NOT run_output MATCHES "Package: stewart-designer" OR NOT run_output MATCHES "libqt6widgets6"
   OR NOT run_output MATCHES "libc6")
  message(FATAL_ERROR "unexpected control fields:\n${run_output}")
endif()

set(root ${WORK}/root)
run(dpkg-deb -x ${deb} ${root})

# The contents against the list.
file(GLOB_RECURSE actual RELATIVE ${root} LIST_DIRECTORIES false ${root}/*)
list(SORT actual)
set(expected)
file(STRINGS ${SOURCE}/installer/package-contents.txt lines)
foreach(line ${lines})
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  if(line MATCHES "^([^ ]+)/ <- ([^ ]+)/$")
    set(dest ${CMAKE_MATCH_1})
    file(GLOB_RECURSE mirrored RELATIVE ${SOURCE}/${CMAKE_MATCH_2} LIST_DIRECTORIES false
         ${SOURCE}/${CMAKE_MATCH_2}/*)
    foreach(f ${mirrored})
      list(APPEND expected ${dest}/${f})
    endforeach()
  else()
    list(APPEND expected ${line})
  endif()
endforeach()
list(SORT expected)
if(NOT actual STREQUAL expected)
  set(missing ${expected})
  list(REMOVE_ITEM missing ${actual})
  set(extra ${actual})
  list(REMOVE_ITEM extra ${expected})
  message(FATAL_ERROR "package contents differ from installer/package-contents.txt\nmissing: ${missing}\n"
                      "unexpected: ${extra}")
endif()

# The unpacked stewart-cli on the unpacked example design.
set(design ${root}/usr/share/stewart-designer/designs/tabletop-sos.stewart.json)
run(${root}/usr/bin/stewart-cli analyze ${design} --json)
if(NOT run_output MATCHES "\"leg_lengths\"")
  message(FATAL_ERROR "stewart-cli analyze printed no leg lengths:\n${run_output}")
endif()
run(${root}/usr/bin/stewart-cli export ${design} --sheet base --dxf ${WORK}/base.dxf)
if(NOT EXISTS ${WORK}/base.dxf)
  message(FATAL_ERROR "the unpacked stewart-cli wrote no sheet")
endif()
run(${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${root}/usr/bin/stewart-designer --version)
if(NOT run_output MATCHES "stewart-designer ${version}")
  message(FATAL_ERROR "the unpacked stewart-designer --version printed: ${run_output}")
endif()

# Installed, the programs find their data beside themselves (<bin>/../share/stewart-designer), so the
# unpacked tree must work where it lies; the build's fallback to the source tree must not be what answers.
file(REAL_PATH ${root} real_root)
set(share ${real_root}/usr/share/stewart-designer)
# The GUI, offscreen with no display and no 3D: started without FILE it shows the shipped example, and its
# --screenshot line names the file it came from, which must be the unpacked one.
set(gui_env ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
    STEWART_RENDER_MODE=unavailable HOME=${WORK}/home XDG_CONFIG_HOME=${WORK}/home/.config)
run(${gui_env} ${root}/usr/bin/stewart-designer --screenshot ${WORK}/start.png --size 1000x700)
string(FIND "${run_output}" "from ${share}/designs/tabletop-sos.stewart.json" at)
if(at LESS 0 OR NOT EXISTS ${WORK}/start.png)
  message(FATAL_ERROR "the unpacked stewart-designer did not start on the unpacked example "
                      "(${share}/designs/tabletop-sos.stewart.json):\n${run_output}")
endif()
# ... and opens an example by its installed path.
run(${gui_env} ${root}/usr/bin/stewart-designer --screenshot ${WORK}/cubic.png --size 1000x700
    ${share}/designs/cubic.stewart.json)
string(FIND "${run_output}" "from ${share}/designs/cubic.stewart.json" at)
file(SIZE ${WORK}/cubic.png cubic_bytes)
if(at LESS 0 OR cubic_bytes LESS 10000)
  message(FATAL_ERROR "the unpacked stewart-designer did not show ${share}/designs/cubic.stewart.json "
                      "(${cubic_bytes} bytes of PNG):\n${run_output}")
endif()
# The CLI reads the unpacked catalogue: a bad file that only the unpacked folder has is reported (by name).
file(WRITE ${share}/catalogue/zz-only-in-the-unpacked-tree.json "{ not json")
execute_process(COMMAND ${CMAKE_COMMAND} -E env HOME=${WORK}/home --unset=XDG_DATA_HOME
                ${root}/usr/bin/stewart-cli choose ${share}/designs/tabletop-sos.stewart.json --kind actuators
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE ${share}/catalogue/zz-only-in-the-unpacked-tree.json)
string(FIND "${out}${err}" "zz-only-in-the-unpacked-tree.json" at)
if(NOT rc EQUAL 0 OR at LESS 0 OR NOT out MATCHES "entries judged")
  message(FATAL_ERROR "the unpacked stewart-cli choose did not read ${share}/catalogue (exit ${rc}):\n"
                      "${out}\n${err}")
endif()

# The unpacked Python module analyses the unpacked design as the unpacked stewart-cli does (no ';' in the
# code: run() would split the argument there).
if(EXISTS ${root}/usr/lib/python3/dist-packages/stewart_designer)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${root}/usr/lib/python3/dist-packages PYTHONDONTWRITEBYTECODE=1
      /usr/bin/python3 -c "print(__import__('stewart_designer').analyze(__import__('stewart_designer').Design.load('${design}')).leg_lengths)")
  if(NOT run_output MATCHES "0\\.")
    message(FATAL_ERROR "the packaged stewart_designer printed no leg lengths:\n${run_output}")
  endif()
endif()

run(${root}/usr/bin/stewart-cli --version)
message(STATUS "package ${deb_name}: ${run_output}")
