# test_package: build the DEB with CPack from the build tree, unpack it with dpkg-deb -x into a temporary
# root, run the unpacked stewart-cli on the unpacked example design, and compare the package's files with
# installer/package-contents.txt. Arguments: SOURCE (source tree), BUILD (build tree), WORK (scratch folder).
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
get_filename_component(deb_name ${deb} NAME)
if(NOT deb_name MATCHES "^stewart-designer_${CMAKE_MATCH_1}_[a-z0-9]+\\.deb$")
  message(FATAL_ERROR "package named ${deb_name}, expected stewart-designer_${CMAKE_MATCH_1}_<arch>.deb")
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
run(${root}/usr/bin/stewart-cli --version)
message(STATUS "package ${deb_name}: ${run_output}")
