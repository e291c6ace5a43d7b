#pragma once
// MathML for the interactive page (report/index.html): expressions printed in
// our expression syntax (expr/printer) read back as presentation MathML, which
// browsers render natively, so the page needs no math library.

#include <string>
#include <vector>

namespace dc::report {

/// The MathML content (no <math> element) of one expression in the text
/// syntax: "cos(90deg - phi)^2/2" becomes a fraction with a superscript.
/// Text that does not read as an expression is shown as <mtext>, never lost.
[[nodiscard]] std::string mathml_expression(const std::string& text);

/// A display equation: the pieces joined by "=", in one <math> element.
[[nodiscard]] std::string mathml_equation(const std::vector<std::string>& pieces);

}  // namespace dc::report
