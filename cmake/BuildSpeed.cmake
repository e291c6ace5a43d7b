# How the build is kept fast on CI's two cores (README, "Building"). None of
# this changes what the code means: only how sources are grouped into
# compilations, how the programs are linked, where debug information lives,
# and how hard the test programs are optimized.

# LLVM's lld (Debian's lld, installed by scripts/setup) links a test program
# in a third of GNU ld's time; GNU ld where lld is missing.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld DERIVCHECK_HAS_LLD)
if(DERIVCHECK_HAS_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# Debug information in a .dwo file beside each object instead of in every
# program that links it: each of the ~85 test programs otherwise carries
# 110 MB of the same DWARF, most of the link's time. gdb reads the .dwo
# files from the build tree. DWARF 4, because Debian 12's valgrind (3.19)
# gives up on split DWARF 5 ("Possibly corrupted debuginfo file", seen here).
option(DERIVCHECK_SPLIT_DWARF "Keep debug information in .dwo files (-gsplit-dwarf)" ON)
if(DERIVCHECK_SPLIT_DWARF AND NOT DERIVCHECK_FUZZ)
  # Only where the build type asks for debug information: -gdwarf-4 alone
  # would turn it on in Release.
  add_compile_options("$<$<CONFIG:Debug,RelWithDebInfo>:-gsplit-dwarf;-gdwarf-4>")
endif()

# GiNaC's headers take about as long to parse as the rest of a typical
# source file takes to compile; with DERIVCHECK_PCH each library parses them
# once, into a precompiled header (dc_precompile_ginac, called in the top
# CMakeLists.txt for every library that includes them). The asan preset turns
# it on; the default build leaves it off, because under a precompiled header
# GCC 12 at -O2 reports false -Warray-bounds, -Wstringop-overflow and
# -Wrestrict on std::string's operator+ (GCC bug 105651), warnings the
# default build keeps as errors. Where it is on, those three are off in the
# libraries, as they are in the test programs (tests/CMakeLists.txt).
option(DERIVCHECK_PCH "Precompile GiNaC's headers once per library" OFF)
function(dc_precompile_ginac)
  if(DERIVCHECK_PCH)
    foreach(target IN LISTS ARGN)
      target_precompile_headers(${target} PRIVATE <ginac/ginac.h>)
      if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
      endif()
    endforeach()
  endif()
endfunction()

# A unity build compiles a library's sources a batch at a time, each batch one
# translation unit that includes its sources: GiNaC's, CLI11's and
# nlohmann::json's headers, most of each file's compile time, are then parsed
# once a batch instead of once a file. Measured on src/cli (18 sources):
# 225 s of CPU one file at a time, 43 s as one unit. The default and asan
# presets turn it on; the dev preset keeps one file a compilation, for fast
# incremental rebuilds and for catching a file that compiles only because a
# neighbour included what it uses. Names in anonymous namespaces must then be
# unique across a library's files.
option(DERIVCHECK_UNITY "Compile each library in batches of sources (unity build)" OFF)
function(dc_unity_build)
  if(DERIVCHECK_UNITY)
    foreach(target IN LISTS ARGN)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endforeach()
  endif()
endfunction()

# dc_unity_build_exclude(folder file folder file ...): files of src/<folder>
# compiled one at a time even in a unity build.
function(dc_unity_build_exclude)
  set(pairs ${ARGN})
  while(pairs)
    list(POP_FRONT pairs folder file)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/${folder}/${file} DIRECTORY ${PROJECT_SOURCE_DIR}/src/${folder}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endwhile()
endfunction()
