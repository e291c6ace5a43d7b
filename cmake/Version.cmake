# The commit derivcheck is built from, for `derivcheck --version`: `git
# describe` at configure time (not again at each commit, which would relink
# every test program; run cmake again to refresh it); in a tarball made by
# `git archive`, the commit git wrote into cmake/commit.txt (export-subst,
# .gitattributes); else "unknown". -DDERIVCHECK_COMMIT=... overrides both
# (distribution builds).
set(DERIVCHECK_COMMIT "" CACHE STRING "Commit shown by --version (empty: from git, or cmake/commit.txt)")

set(derivcheck_commit "${DERIVCHECK_COMMIT}")
if(derivcheck_commit STREQUAL "")
  find_package(Git QUIET)
  if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
    execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=12
                    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                    OUTPUT_VARIABLE derivcheck_commit OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE git_result ERROR_QUIET)
    if(NOT git_result EQUAL 0)
      set(derivcheck_commit "")
    endif()
  endif()
endif()
if(derivcheck_commit STREQUAL "")
  file(STRINGS "${PROJECT_SOURCE_DIR}/cmake/commit.txt" archived_commit LIMIT_COUNT 1)
  if(archived_commit AND NOT archived_commit MATCHES "Format")
    set(derivcheck_commit "${archived_commit}")
  else()
    set(derivcheck_commit "unknown")
  endif()
endif()
set(DERIVCHECK_BUILD_COMMIT "${derivcheck_commit}")
