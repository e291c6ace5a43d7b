#pragma once
// The report's derivation.pdf, built from the generated LaTeX and figures
// with latexmk and rsvg-convert when they are installed: in a fresh scratch
// directory, without a shell.

#include <optional>
#include <string>

#include "report/report_files.hpp"

namespace dc::cli {

/// The outcome of build_pdf: the PDF's bytes, or none; and the line to print
/// about it once the report is written.
struct Pdf {
  std::optional<std::string> bytes;
  std::string note;
};

/// Whether an executable named `program` is in a directory of $PATH.
[[nodiscard]] bool on_path(const std::string& program);

/// derivation.pdf from `files` (derivation.tex and figures/*.svg), when
/// LaTeX is here. Everything it reads comes from `files` in memory and is
/// written into a scratch directory (never read back from `out`, where a
/// file could be a link to something else); the PDF comes back as bytes, for
/// write_report to put in place with the rest of the report. Never throws.
[[nodiscard]] Pdf build_pdf(const report::ReportFiles& files, const std::string& out);

}  // namespace dc::cli
