# ctest script: with DERIVCHECK_STATIC, build/derivcheck needs no shared
# library but the C library's (GiNaC, CLN, GMP, toml++ and the C++ runtime
# are inside it), and it starts and checks a claim, which it could not if
# GiNaC's globals were built after ours (cmake/Dependencies.cmake).
# Arguments: -DREADELF=... -DPROGRAM=...
cmake_policy(SET CMP0057 NEW)  # if(... IN_LIST ...)

execute_process(COMMAND ${READELF} -d ${PROGRAM} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${READELF} -d failed on ${PROGRAM}")
endif()
string(REGEX MATCHALL "Shared library: \\[[^]]+\\]" needed "${dynamic}")
set(allowed "libc.so.6" "libm.so.6" "ld-linux-x86-64.so.2" "libpthread.so.0" "libdl.so.2")
foreach(entry IN LISTS needed)
  string(REGEX REPLACE ".*\\[(.*)\\]" "\\1" library "${entry}")
  if(NOT library IN_LIST allowed)
    message(FATAL_ERROR "${PROGRAM} needs the shared library ${library}; "
                        "DERIVCHECK_STATIC links everything but the C library into it")
  endif()
endforeach()
if(NOT needed)
  message(FATAL_ERROR "readelf listed no shared library at all for ${PROGRAM}; this test cannot tell")
endif()

execute_process(COMMAND ${PROGRAM} prove "cos(x)^2 + sin(x)^2" "1"
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "PROVED")
  message(FATAL_ERROR "${PROGRAM} prove gave exit ${rc}: ${out}")
endif()
message(STATUS "${PROGRAM} needs only: ${needed}; it proves sin^2 + cos^2 = 1")
