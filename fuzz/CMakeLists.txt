# libFuzzer targets (scripts/fuzz builds and runs them). Every first-party
# library is instrumented through dc_warnings when DERIVCHECK_FUZZ is on;
# GiNaC and CLN are not (they are built with g++ by Debian).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DERIVCHECK_FUZZ needs clang and libFuzzer: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# Target name -> the libraries it exercises.
set(fuzz_parser_libraries dc_trig)
set(fuzz_loader_libraries dc_derivation)
set(fuzz_verify_libraries dc_report dc_kernel dc_derivation)

foreach(name IN ITEMS parser loader verify)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_${name}_libraries} dc_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
