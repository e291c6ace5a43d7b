#pragma once
// What `derivcheck --version` prints: the release and the commit it was
// built from (cmake/Version.cmake).

namespace dc::cli {

/// "derivcheck 0.1.0 (commit 1a2b3c4d5e6f)", or "(commit unknown)" when the
/// build knew none.
[[nodiscard]] const char* version_line();

}  // namespace dc::cli
