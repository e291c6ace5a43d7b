#pragma once
// One table of GiNaC symbols per derivation or command. GiNaC compares symbols
// by identity, so two tables would make `x - x` nonzero (docs/architecture.md, "What we measured
// about GiNaC").

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <ginac/ginac.h>

namespace dc::expr {

class SymbolTable {
 public:
  /// When `open`, unknown identifiers become new symbols; when closed, they are
  /// an error for the parser (derivation files declare their angles).
  explicit SymbolTable(bool open = true) : open_(open) {}

  /// Declares `name` (if new) with a TeX spelling (default_tex_name if
  /// empty); returns its symbol. Redeclaring keeps the first symbol.
  GiNaC::symbol declare(const std::string& name, const std::string& tex = {});
  /// The symbol for `name`, declaring it if the table is open; nullopt if
  /// the table is closed and `name` is unknown.
  [[nodiscard]] std::optional<GiNaC::symbol> lookup(std::string_view name);
  [[nodiscard]] std::optional<GiNaC::symbol> find(std::string_view name) const;

  [[nodiscard]] bool open() const { return open_; }
  void set_open(bool open) { open_ = open; }

  /// Declaration order: the printer orders factors by it (ω before φ before κ).
  /// Symbols from elsewhere sort after all declared ones.
  [[nodiscard]] std::size_t order_of(const GiNaC::symbol& s) const;
  [[nodiscard]] std::string tex_of(const GiNaC::symbol& s) const;
  [[nodiscard]] const std::vector<GiNaC::symbol>& symbols() const { return symbols_; }

 private:
  bool open_;
  std::vector<GiNaC::symbol> symbols_;
  std::vector<std::string> tex_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

/// TeX for a plain name: Greek letter names become their commands
/// ("omega" -> "\omega"), a trailing number becomes a subscript
/// ("t12" -> "t_{12}"), other names stay as written.
[[nodiscard]] std::string default_tex_name(const std::string& name);

/// The ASCII name for a Greek letter written as one UTF-8 character
/// ("ω" -> "omega", "ϕ" -> "phi"), or nullopt.
[[nodiscard]] std::optional<std::string> greek_letter_name(std::string_view utf8_letter);

/// True for names the expression syntax reserves: sin cos tan sqrt pi deg.
[[nodiscard]] bool is_reserved_name(std::string_view name);

}  // namespace dc::expr
