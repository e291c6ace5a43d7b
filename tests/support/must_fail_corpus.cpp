#include "support/must_fail_corpus.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <toml++/toml.h>

#include "support/test_support.hpp"

namespace dc::test {
namespace {

[[noreturn]] void bad_manifest(const std::string& message) {
  std::fprintf(stderr, "tests/corpus/must-fail.toml: %s\n", message.c_str());
  std::abort();
}

std::string text_of(const toml::table& table, std::string_view key) {
  return table[key].value_or(std::string());
}

Mutation read_mutation(const toml::table& t) {
  Mutation m;
  m.name = text_of(t, "name");
  m.defect = text_of(t, "defect");
  m.of = text_of(t, "of");
  m.in_step = text_of(t, "in-step");
  m.replace = text_of(t, "replace");
  m.by = text_of(t, "by");
  m.insert_before = text_of(t, "insert-before");
  m.text = text_of(t, "text");
  m.delete_claim = text_of(t, "delete-claim");
  m.delete_step = t["delete-step"].value_or(false);
  m.copy_of = text_of(t, "copy-of");
  m.new_id = text_of(t, "new-id");
  if (const toml::table* fails = t["fails"].as_table()) {
    m.fails_step = text_of(*fails, "step");
    m.fails_claim = text_of(*fails, "claim");
    m.verdict = text_of(*fails, "verdict");
  }
  m.error = text_of(t, "error");
  const int edits = !m.replace.empty() + !m.insert_before.empty() + !m.delete_claim.empty() +
                    m.delete_step + !m.copy_of.empty();
  if (m.name.empty() || m.defect.empty() || m.of.empty() || edits != 1 ||
      (m.error.empty() == m.verdict.empty())) {
    bad_manifest("mutation '" + m.name +
                 "' needs name, defect, of, exactly one edit, and either error or fails");
  }
  return m;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

std::string trimmed(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  const auto last = line.find_last_not_of(" \t");
  return first == std::string::npos ? "" : line.substr(first, last - first + 1);
}

bool is_header(const std::string& line) { return line.starts_with("["); }

struct Range {
  std::size_t begin = 0, end = 0;  // [begin, end) in lines
};

// The [[steps]] table whose id is `id`: its header up to the next [[steps]]
// header (or the end of the file).
Range step_range(const std::vector<std::string>& lines, const std::string& id) {
  const std::string id_line = "id = \"" + id + "\"";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] != "[[steps]]") continue;
    if (i + 1 >= lines.size() || trimmed(lines[i + 1]) != id_line) continue;
    std::size_t end = i + 1;
    while (end < lines.size() && lines[end] != "[[steps]]") ++end;
    return {i, end};
  }
  throw std::runtime_error("no step with " + id_line);
}

// Where the consecutive lines of `block` (compared trimmed) occur in
// `scope`; throws unless exactly once.
Range the_lines(const std::vector<std::string>& lines, Range scope, const std::string& block) {
  const std::vector<std::string> wanted = split_lines(block);
  std::size_t found = scope.end, count = 0;
  for (std::size_t i = scope.begin; i + wanted.size() <= scope.end; ++i) {
    bool match = true;
    for (std::size_t k = 0; k < wanted.size() && match; ++k) {
      match = trimmed(lines[i + k]) == trimmed(wanted[k]);
    }
    if (match) {
      found = i;
      ++count;
    }
  }
  if (count != 1) {
    throw std::runtime_error("'" + block + "' occurs " + std::to_string(count) +
                             " times where the edit applies, not once");
  }
  return {found, found + wanted.size()};
}

void replace_lines(std::vector<std::string>& lines, Range range, const std::string& text) {
  const std::vector<std::string> added =
      text.empty() ? std::vector<std::string>{} : split_lines(text);
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(range.begin),
              lines.begin() + static_cast<std::ptrdiff_t>(range.end));
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(range.begin), added.begin(),
               added.end());
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

}  // namespace

const std::vector<Mutation>& must_fail_corpus() {
  static const std::vector<Mutation> corpus = [] {
    std::vector<Mutation> mutations;
    toml::table manifest;
    try {
      manifest = toml::parse_file(source_path("tests/corpus/must-fail.toml"));
    } catch (const toml::parse_error& e) {
      bad_manifest(std::string(e.description()));
    }
    const toml::array* entries = manifest["mutation"].as_array();
    if (entries == nullptr) bad_manifest("no [[mutation]] tables");
    for (const toml::node& entry : *entries) {
      const toml::table* table = entry.as_table();
      if (table == nullptr) bad_manifest("[[mutation]] must be tables");
      mutations.push_back(read_mutation(*table));
    }
    return mutations;
  }();
  return corpus;
}

const Mutation& must_fail(const std::string& name) {
  for (const Mutation& m : must_fail_corpus()) {
    if (m.name == name) return m;
  }
  bad_manifest("no mutation named '" + name + "'");
}

std::string mutant_text(const Mutation& m) {
  std::vector<std::string> lines = split_lines(read_text(source_path(m.of)));
  if (lines.empty()) throw std::runtime_error("cannot read " + m.of);
  const Range scope = m.in_step.empty() ? Range{0, lines.size()} : step_range(lines, m.in_step);
  if (!m.replace.empty()) {
    replace_lines(lines, the_lines(lines, scope, m.replace), m.by);
  } else if (!m.insert_before.empty()) {
    const std::size_t at = the_lines(lines, scope, m.insert_before).begin;
    replace_lines(lines, {at, at}, m.text);
  } else if (!m.delete_claim.empty()) {
    // The claim's table: from its header through the line before the next
    // header, so the blank line above the next table goes with it.
    const std::size_t at = the_lines(lines, scope, m.delete_claim).begin;
    std::size_t begin = at;
    while (begin > scope.begin && !is_header(lines[begin])) --begin;
    if (lines[begin] != "[[steps.claims]]") throw std::runtime_error("the line is not in a claim");
    std::size_t end = at + 1;
    while (end < scope.end && !is_header(lines[end])) ++end;
    replace_lines(lines, {begin, end}, "");
  } else if (m.delete_step) {
    if (m.in_step.empty()) throw std::runtime_error("delete-step needs in-step");
    replace_lines(lines, scope, "");
  } else {
    const Range copy = step_range(lines, m.copy_of);
    std::vector<std::string> block(lines.begin() + static_cast<std::ptrdiff_t>(copy.begin),
                                   lines.begin() + static_cast<std::ptrdiff_t>(copy.end));
    block[1] = "id = \"" + m.new_id + "\"";
    std::string text = joined(block);
    text.pop_back();
    replace_lines(lines, scope, text);
  }
  return joined(lines);
}

std::string must_fail_file(const std::string& name) {
  static const TempDir dir;
  const std::string path = dir / (name + ".toml");
  write_text(path, mutant_text(must_fail(name)));
  return path;
}

}  // namespace dc::test
