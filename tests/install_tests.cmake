# Tests of what `cmake --install` and cpack ship, the schema and the CI
# examples (issue 19); included from tests/CMakeLists.txt.

# The man page says what --help says (both come from configure_app).
add_test(NAME install_man_page_matches_help
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_man_page_test.py
                 $<TARGET_FILE:derivcheck> ${PROJECT_BINARY_DIR}/derivcheck.1)

# cpack's .deb, unpacked and run from another folder. cpack stages a copy of
# the install; about 10 s on two cores.
add_test(NAME install_deb_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_deb_package PROPERTIES TIMEOUT 300)

# Every shipped and test derivation against docs/derivation.schema.json (the
# Debian python3-jsonschema, as scripts/setup installs), and edits the schema
# rejects rejected by the loader.
add_test(NAME install_derivation_schema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_schema_test.py
                 $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})

# The pre-commit hook's entry and the CI examples' derivcheck commands.
add_test(NAME install_ci_examples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_ci_examples_test.py
                 $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
