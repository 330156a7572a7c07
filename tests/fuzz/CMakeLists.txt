# tests/fuzz: one fuzz target per parser of outside input (docs/testing.md would list them; the README's test
# command runs them). A target is fuzz_NAME.cpp defining LLVMFuzzerTestOneInput and one line below:
#   stewart_add_fuzzer(NAME LIBS <what it parses with> [SEEDS <folders of seed inputs>])
# Its inputs: tests/fuzz/corpus/NAME (the stored corpus, minimised), the SEEDS folders (e.g. tests/data) and
# tests/fuzz/regressions/NAME (every input that ever crashed it; a crash found is added there and fixed).
#
# With clang and STEWART_BUILD_FUZZERS (the `fuzz` preset) each target is a libFuzzer binary and its test
# (label fuzz) runs every stored input and then STEWART_FUZZ_RUNS new ones from a fixed seed; with the
# environment variable STEWART_FUZZ_SECONDS set it fuzzes that long instead (installer/bootstrap.sh check fuzz S).
# With any other compiler each target links replay_main.cpp and its test (label fuzz) runs the stored inputs
# only, so the release and the ASan runs of the suite keep every regression input passing.
set(STEWART_FUZZ_RUNS 5000 CACHE STRING "New inputs per fuzz target in the test suite's short run")
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
if(STEWART_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(_libfuzzer ON)
else()
  set(_libfuzzer OFF)
  add_library(stewart_fuzz_replay OBJECT replay_main.cpp)
  stewart_set_warnings(stewart_fuzz_replay)
endif()

function(stewart_add_fuzzer NAME)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${NAME} ${NAME}.cpp)
  target_link_libraries(${NAME} PRIVATE ${F_LIBS})
  target_compile_definitions(${NAME} PRIVATE STEWART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  stewart_set_warnings(${NAME})
  set(_inputs ${_fuzz_dir}/corpus/${NAME} ${F_SEEDS} ${_fuzz_dir}/regressions/${NAME})
  if(_libfuzzer)
    target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build tree's corpus (first folder), never into the source tree.
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${NAME})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME ${NAME} COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${NAME}> -DRUNS=${STEWART_FUZZ_RUNS}
             "-DINPUTS=${_work};${_inputs}" -P ${_fuzz_dir}/run_fuzzer.cmake)
    # No overall limit, so that STEWART_FUZZ_SECONDS can be long: every input has libFuzzer's -timeout=10.
    set_tests_properties(${NAME} PROPERTIES LABELS fuzz TIMEOUT 0)
  else()
    target_link_libraries(${NAME} PRIVATE stewart_fuzz_replay)
    add_test(NAME ${NAME} COMMAND ${NAME} ${_inputs})
    set_tests_properties(${NAME} PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
endfunction()

# The design file reader (io/design_file.h): any bytes, read as a *.stewart.json.
stewart_add_fuzzer(fuzz_design_file LIBS Stewart::core SEEDS ${PROJECT_SOURCE_DIR}/tests/data
                   ${PROJECT_SOURCE_DIR}/resources/designs)
# stewart-cli's option values: --pose and --guess lists, --lengths, AXIS:MIN:MAX:N, metric and number options.
stewart_add_fuzzer(fuzz_cli_options LIBS Stewart::cli)
# stewart-cli's command-line parser (arguments.h): any words against every command's option table.
stewart_add_fuzzer(fuzz_arguments LIBS Stewart::cli)
# The reference-trajectory CSV parser (control/reference.h): any bytes, read as simulate's file:PATH.csv.
stewart_add_fuzzer(fuzz_reference_csv LIBS Stewart::core SEEDS ${PROJECT_SOURCE_DIR}/tests/data/references)
# The component catalogue reader (catalogue/catalogue.h): any bytes as a catalogue file; what loads is judged
# and chosen into the study's design.
stewart_add_fuzzer(fuzz_catalogue LIBS Stewart::core SEEDS ${PROJECT_SOURCE_DIR}/resources/catalogue)
