# Untrusted: the output formats of `derivcheck verify`. Accepts only the
# kernel's checked results; prints verdicts, never makes them.
add_library(dc_report STATIC
  claim_text.cpp
  verification_report.cpp
  xml_text.cpp
  xml_printer.cpp
  text_writer.cpp
  json_writer.cpp
  counterexample_json.cpp
  # derivcheck matrix: text, JSON and code of a matrix and its claims.
  matrix_header.cpp
  matrix_claims_output.cpp
  matrix_code.cpp
  matrix_writer.cpp
  matrix_inverse_writer.cpp
  junit_writer.cpp
  sarif_writer.cpp
  github_writer.cpp
  notation.cpp
  simplification.cpp
  derivation_document.cpp
  figure_specs.cpp
  markdown_writer.cpp
  latex_writer.cpp
  report_files.cpp
  explain.cpp)
target_link_libraries(dc_report
  PUBLIC dc_kernel dc_figures dc_diag
  PRIVATE dc_io dc_warnings nlohmann_json::nlohmann_json)
