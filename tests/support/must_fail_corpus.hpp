#pragma once
// The must-fail corpus (tests/corpus/must-fail.toml): each defect is a small
// edit of a shipped derivation file, named for the defect, with what must
// fail. The edited text is made here, so the corpus holds no copies.

#include <string>
#include <vector>

namespace dc::test {

struct Mutation {
  std::string name;     ///< the defect's name, e.g. "wrong-side"
  std::string defect;   ///< one sentence: what is wrong
  std::string of;       ///< the shipped file edited, relative to the source tree
  std::string in_step;  ///< the step whose block is edited ("" for the whole file)
  // The edit: exactly one of these is set (see tests/corpus/must-fail.toml).
  std::string replace, by;    ///< whole lines (compared trimmed), and what takes their place
  std::string insert_before;  ///< whole lines, with `text` put above them
  std::string text;
  std::string delete_claim;     ///< a line of the claim whose [[steps.claims]] table goes
  bool delete_step = false;     ///< the whole [[steps]] table of in_step goes
  std::string copy_of, new_id;  ///< in_step's table replaced by step copy_of's, renamed new_id
  // What must fail: a claim of a step, a setup claim, or a load error.
  std::string fails_step;
  std::string fails_claim;  ///< the start of the claim's statement
  std::string verdict;      ///< "refuted" or "unproved"
  std::string error;        ///< "LINE:COL: error: message" for a load error
};

/// Every mutation of tests/corpus/must-fail.toml, in file order. Aborts the
/// test program with a message on a malformed manifest.
const std::vector<Mutation>& must_fail_corpus();

/// The mutation called `name` (aborts if there is none).
const Mutation& must_fail(const std::string& name);

/// The edited text of `mutation.of`. Throws std::runtime_error, saying why,
/// if the edit does not apply to exactly one place.
std::string mutant_text(const Mutation& mutation);

/// The mutant written as NAME.toml in a directory of this test process
/// (removed at exit); returns its path.
std::string must_fail_file(const std::string& name);

}  // namespace dc::test
