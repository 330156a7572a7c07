# stewart_set_warnings(TARGET): the project's warning set, applied per target (no global flags).
# STEWART_WARNINGS_AS_ERRORS makes every warning of the set an error; installer/bootstrap.sh's build (the one CI
# runs) turns it on, so a warning fails CI instead of scrolling past.
option(STEWART_WARNINGS_AS_ERRORS "Treat the project's compiler warnings as errors (-Werror)" OFF)

function(stewart_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
    # GCC 12's -Wrestrict reports overlapping copies inside libstdc++'s std::string operator+ (inlined from
    # `"text" + std::string(...)`) that cannot happen; GCC 13 does not.
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
    $<$<AND:$<BOOL:${STEWART_WARNINGS_AS_ERRORS}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)
endfunction()
