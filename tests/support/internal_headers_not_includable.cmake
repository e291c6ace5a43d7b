# ctest script: an internal header of the kernel (or of trig) cannot be
# included from outside its layer, neither by its usual spelling (it is not
# on the include path the layer above gets) nor by its path under src/ (its
# guard refuses it). A public header compiles with the same flags, so a
# failure is the header's, not the flags'.
# Arguments: -DCXX=... -DINCLUDES=dir|dir|... -DHEADER=kernel/result_maker.hpp
#            -DPATH_UNDER_SRC=kernel/internal/kernel/result_maker.hpp
#            -DPUBLIC_HEADER=kernel/check.hpp -DGUARD_MESSAGE=... -DWORK_DIR=...

string(REPLACE "|" ";" include_dirs "${INCLUDES}")
set(flags -std=c++20 -fsyntax-only)
foreach(dir IN LISTS include_dirs)
  list(APPEND flags "-I${dir}")
endforeach()
file(MAKE_DIRECTORY ${WORK_DIR})

# Compiles a file that includes `header`; sets `rc` and `errors`.
function(compile_including header rc errors)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(source ${WORK_DIR}/${name}.cpp)
  file(WRITE ${source} "#include \"${header}\"\n")
  execute_process(COMMAND ${CXX} ${flags} ${source} RESULT_VARIABLE result ERROR_VARIABLE err
                  OUTPUT_QUIET)
  set(${rc} ${result} PARENT_SCOPE)
  set(${errors} "${err}" PARENT_SCOPE)
endfunction()

compile_including(${PUBLIC_HEADER} rc errors)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the public header ${PUBLIC_HEADER} does not compile with these flags:\n${errors}")
endif()

compile_including(${HEADER} rc errors)
if(rc EQUAL 0)
  message(FATAL_ERROR "${HEADER} can be included from outside its layer")
endif()
string(FIND "${errors}" "${HEADER}: No such file or directory" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${HEADER} failed for another reason than not being found:\n${errors}")
endif()

compile_including(${PATH_UNDER_SRC} rc errors)
if(rc EQUAL 0)
  message(FATAL_ERROR "${PATH_UNDER_SRC} can be included from outside its layer")
endif()
string(FIND "${errors}" "${GUARD_MESSAGE}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${PATH_UNDER_SRC} failed without its guard's message:\n${errors}")
endif()
message(STATUS "${HEADER}: not includable from outside its layer")
