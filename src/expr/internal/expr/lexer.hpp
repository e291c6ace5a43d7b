#pragma once
#ifndef DC_EXPR_INTERNAL
#error "an expr-internal header: only src/expr includes it (src/expr/CMakeLists.txt)"
#endif
// Internal to the expression layer: the parser's lexer, UTF-8 text to tokens
// with 1-based positions (columns in code points).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "expr/limits.hpp"
#include "expr/source_position.hpp"

namespace dc::expr::detail {

enum class TokenKind {
  number,
  identifier,
  plus,
  minus,
  star,
  slash,
  caret,
  left_paren,
  right_paren,
  degree_sign,
  end,
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string text;  ///< as written (numbers, identifiers: the ASCII name)
  SourcePosition position;
  std::size_t byte_offset = 0;
  bool touches_previous = false;  ///< no whitespace before it ("90deg", "90°")
};

/// How a token is named in an error message.
std::string describe(const Token& t);

/// "U+00B0" for a code point.
std::string code_point_label(std::uint32_t cp);

// Splits UTF-8 text into tokens, tracking 1-based line and column (in code
// points). Rejects invalid UTF-8 and characters outside the syntax.
class Lexer {
 public:
  Lexer(std::string_view text, SourcePosition origin, const Limits& limits)
      : text_(text), position_(origin), limits_(limits) {}

  Token next();

 private:
  static bool is_ascii_letter(unsigned char c);
  static bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

  unsigned char peek_byte(std::size_t ahead = 0) const;

  // Advances over one ASCII byte that is not a newline.
  void advance_ascii();

  bool skip_whitespace();

  Token lex_number(Token t);

  Token lex_identifier(Token t);

  Token lex_operator(Token t, char c);

  // Decodes one UTF-8 sequence starting at offset_; returns its code point and
  // byte length, or throws at the offending byte.
  std::pair<std::uint32_t, std::size_t> decode_utf8() const;

  static std::string hex_byte(unsigned char b);

  Token lex_non_ascii(Token t);

  std::string_view text_;
  SourcePosition position_;
  std::size_t offset_ = 0;
  const Limits& limits_;
};

}  // namespace dc::expr::detail
