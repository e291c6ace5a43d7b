# The libraries derivcheck builds on, all Debian -dev packages (scripts/setup
# installs them), and how the programs link them.
#
# DERIVCHECK_STATIC (default ON): the programs carry GiNaC, CLN, GMP and the
# C++ runtime inside them, from Debian's archives (libginac.a, libcln.a,
# libgmp.a, libstdc++.a): a process starts in about a third of the time, as
# nothing is relocated at load (bench/results.md, "Start-up"), and the binary
# runs on any machine with the same C library. Where an archive is missing the
# build says so and links that library dynamically. -DDERIVCHECK_STATIC=OFF
# is the dynamic build. The sanitizer and fuzzing builds link dynamically
# whatever the option says: AddressSanitizer must replace the C++ runtime's
# operator new and delete, and LeakSanitizer's one suppression
# (.ci/lsan.supp) names CLN's start-up leak by its shared library.

option(DERIVCHECK_STATIC "Link GiNaC, CLN, GMP and the C++ runtime statically into the programs" ON)

# GiNaC and CLN ship pkg-config files but no CMake packages (docs/architecture.md, "What we measured about GiNaC").
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)

# dc_algebra: GiNaC, CLN and GMP, for dc_expr and everything above it.
add_library(dc_algebra INTERFACE)
set(DERIVCHECK_ALGEBRA_STATIC OFF)
if(DERIVCHECK_STATIC AND NOT DERIVCHECK_SANITIZE AND NOT DERIVCHECK_FUZZ)
  find_library(DERIVCHECK_GINAC_ARCHIVE libginac.a HINTS ${GINAC_LIBRARY_DIRS})
  find_library(DERIVCHECK_CLN_ARCHIVE libcln.a HINTS ${CLN_LIBRARY_DIRS})
  find_library(DERIVCHECK_GMP_ARCHIVE libgmp.a)
  if(DERIVCHECK_GINAC_ARCHIVE AND DERIVCHECK_CLN_ARCHIVE AND DERIVCHECK_GMP_ARCHIVE)
    set(DERIVCHECK_ALGEBRA_STATIC ON)
  else()
    message(STATUS "derivcheck: libginac.a, libcln.a or libgmp.a not found; linking GiNaC dynamically")
  endif()
endif()
if(DERIVCHECK_ALGEBRA_STATIC)
  target_include_directories(dc_algebra SYSTEM INTERFACE ${GINAC_INCLUDE_DIRS} ${CLN_INCLUDE_DIRS})
  # The whole of GiNaC and CLN, placed before the program's own objects:
  # static constructors run in link order, and GiNaC's globals (Pi, the
  # function table) must exist before ours are built from them, as when
  # the shared libraries are loaded first. Pulling in only the members used,
  # after our objects, starts the program on a null GiNaC::Pi (seen here).
  # GMP has no constructors and follows as a plain archive.
  target_link_options(dc_algebra INTERFACE
    "SHELL:-Wl,--whole-archive ${DERIVCHECK_GINAC_ARCHIVE} ${DERIVCHECK_CLN_ARCHIVE} -Wl,--no-whole-archive")
  target_link_libraries(dc_algebra INTERFACE ${DERIVCHECK_GMP_ARCHIVE})
else()
  target_link_libraries(dc_algebra INTERFACE PkgConfig::GINAC PkgConfig::CLN)
endif()

# dc_toml: toml++ compiled into dc_derivation (src/derivation/toml_library.cpp)
# rather than Debian's libtomlplusplus.so, so no C++ library is left shared.
add_library(dc_toml INTERFACE)
get_target_property(DERIVCHECK_TOML_INCLUDES tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(dc_toml SYSTEM INTERFACE ${DERIVCHECK_TOML_INCLUDES})
target_compile_definitions(dc_toml INTERFACE TOML_HEADER_ONLY=0)

# The C++ runtime inside a program (derivcheck and its test twin): only where
# every C++ library it links is an archive, so that one runtime runs in it.
function(dc_static_runtime target)
  if(DERIVCHECK_ALGEBRA_STATIC)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()
