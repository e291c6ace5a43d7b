# ctest script: the production binary defines no fault-injection symbol, and
# the fault-injected test binary does (so this test can tell them apart).
# Arguments: -DNM=... -DPRODUCTION=... -DFAULT_INJECTED=...

function(defined_fault_symbols binary out)
  execute_process(COMMAND ${NM} -C --defined-only ${binary}
                  OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${binary}")
  endif()
  string(REGEX MATCHALL "[^\n]*(fault_seam|inject_fault)[^\n]*" found "${symbols}")
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

defined_fault_symbols(${PRODUCTION} in_production)
if(in_production)
  message(FATAL_ERROR "the production binary defines fault-injection symbols: ${in_production}")
endif()
defined_fault_symbols(${FAULT_INJECTED} in_test_binary)
if(NOT in_test_binary)
  message(FATAL_ERROR "the fault-injected binary defines no fault hook; this test cannot tell")
endif()
message(STATUS "production binary: no fault hook; fault-injected binary: ${in_test_binary}")
