# Precompiled third-party headers. Eigen, GoogleTest and CLI11 are most of what the compiler
# reads in each of our translation units (a test file spends about a third of its compile
# time parsing gtest, gmock and Eigen); parsing them once per target cuts a cold build by a
# large part, which is what keeps CI's sanitizer builds inside its time limit. Only
# third-party and standard headers go in: a header of ours there would hide a missing
# #include. Off by default: GCC 12 forgets that a precompiled header's contents are system
# headers, so libstdc++'s false -O3 middle-end warnings (-Wstringop-overflow on string
# concatenation, GCC bug 105329) surface in our files and -Werror fails.
option(AUVPLAN_PCH "Precompile the third-party headers (Eigen, GoogleTest, CLI11)" OFF)

set(AUVPLAN_PCH_COMMON <Eigen/Dense> <algorithm> <cmath> <cstdint> <filesystem> <functional>
  <limits> <optional> <sstream> <string> <vector>)

# auvplan_precompile(TARGET HEADERS...): TARGET precompiles the common set plus HEADERS.
function(auvplan_precompile target)
  if(NOT AUVPLAN_PCH)
    return()
  endif()
  target_precompile_headers(${target} PRIVATE ${AUVPLAN_PCH_COMMON} ${ARGN})
  # A header that cannot be used (flags differ) would be parsed again silently; make it loud.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Winvalid-pch>)
endfunction()

# auvplan_reuse_precompiled(TARGET FROM): TARGET, built with FROM's flags, uses FROM's header.
function(auvplan_reuse_precompiled target from)
  if(NOT AUVPLAN_PCH)
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${from})
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Winvalid-pch>)
endfunction()
