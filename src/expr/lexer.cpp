#include "expr/lexer.hpp"

#include <cstdio>

#include "expr/symbol_table.hpp"

namespace dc::expr::detail {

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::end:
      return "the end of the expression";
    case TokenKind::number:
      return "number '" + t.text + "'";
    case TokenKind::identifier:
      return "'" + t.text + "'";
    default:
      return "'" + t.text + "'";
  }
}

std::string code_point_label(std::uint32_t cp) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(cp));
  return buffer;
}

Token Lexer::next() {
  const bool had_space = skip_whitespace();
  Token t;
  t.position = position_;
  t.byte_offset = offset_;
  t.touches_previous = !had_space;
  if (offset_ >= text_.size()) return t;

  const unsigned char c = static_cast<unsigned char>(text_[offset_]);
  if (c >= '0' && c <= '9') return lex_number(t);
  if (c == '.') {
    throw SourceError(position_, "a number must start with a digit (write 0.5, not .5)");
  }
  if (is_ascii_letter(c) || c == '_') return lex_identifier(t);
  if (c < 0x80) return lex_operator(t, static_cast<char>(c));
  return lex_non_ascii(t);
}

bool Lexer::is_ascii_letter(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

unsigned char Lexer::peek_byte(std::size_t ahead) const {
  return offset_ + ahead < text_.size() ? static_cast<unsigned char>(text_[offset_ + ahead]) : 0;
}

void Lexer::advance_ascii() {
  ++offset_;
  ++position_.column;
}

bool Lexer::skip_whitespace() {
  bool skipped = false;
  while (offset_ < text_.size()) {
    const char c = text_[offset_];
    if (c == ' ' || c == '\t' || c == '\r') {
      advance_ascii();
    } else if (c == '\n') {
      ++offset_;
      ++position_.line;
      position_.column = 1;
    } else {
      break;
    }
    skipped = true;
  }
  return skipped;
}

Token Lexer::lex_number(Token t) {
  std::size_t digits = 0;
  while (is_digit(peek_byte())) {
    t.text += static_cast<char>(peek_byte());
    advance_ascii();
    ++digits;
  }
  if (peek_byte() == '.') {
    t.text += '.';
    advance_ascii();
    if (!is_digit(peek_byte())) {
      throw SourceError(position_, "expected digits after the decimal point in '" + t.text + "'");
    }
    while (is_digit(peek_byte())) {
      t.text += static_cast<char>(peek_byte());
      advance_ascii();
      ++digits;
    }
  }
  if (digits > limits_.max_literal_digits) {
    throw SourceError(t.position, "number literal has " + std::to_string(digits) +
                                      " digits, over the limit of " +
                                      std::to_string(limits_.max_literal_digits) +
                                      " (raise it with --max-literal-digits)");
  }
  t.kind = TokenKind::number;
  return t;
}

Token Lexer::lex_identifier(Token t) {
  while (is_ascii_letter(peek_byte()) || is_digit(peek_byte()) || peek_byte() == '_') {
    t.text += static_cast<char>(peek_byte());
    advance_ascii();
  }
  t.kind = TokenKind::identifier;
  return t;
}

Token Lexer::lex_operator(Token t, char c) {
  switch (c) {
    case '+':
      t.kind = TokenKind::plus;
      break;
    case '-':
      t.kind = TokenKind::minus;
      break;
    case '*':
      t.kind = TokenKind::star;
      break;
    case '/':
      t.kind = TokenKind::slash;
      break;
    case '^':
      t.kind = TokenKind::caret;
      break;
    case '(':
      t.kind = TokenKind::left_paren;
      break;
    case ')':
      t.kind = TokenKind::right_paren;
      break;
    default: {
      std::string shown;
      if (c == '\0') {
        shown = "NUL byte";
      } else if (c < 0x20 || c == 0x7f) {
        shown = "control character " + code_point_label(static_cast<std::uint32_t>(c));
      } else {
        shown = std::string("character '") + c + "'";
      }
      std::string hint;
      if (c == ',') hint = " (functions take one argument)";
      if (c == '[' || c == '{') hint = " (use parentheses for grouping)";
      throw SourceError(position_, "unexpected " + shown + hint);
    }
  }
  t.text = std::string(1, c);
  advance_ascii();
  return t;
}

std::pair<std::uint32_t, std::size_t> Lexer::decode_utf8() const {
  const unsigned char lead = peek_byte();
  std::size_t length = 0;
  std::uint32_t cp = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    cp = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    cp = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    cp = lead & 0x07u;
  } else {
    throw SourceError(position_, "invalid UTF-8 byte " + hex_byte(lead));
  }
  for (std::size_t i = 1; i < length; ++i) {
    const unsigned char b = peek_byte(i);
    if (offset_ + i >= text_.size() || (b & 0xC0u) != 0x80u) {
      throw SourceError(position_, "invalid UTF-8 sequence starting with byte " + hex_byte(lead));
    }
    cp = (cp << 6) | (b & 0x3Fu);
  }
  const bool overlong = (length == 3 && cp < 0x800) || (length == 4 && cp < 0x10000);
  if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    throw SourceError(position_, "invalid UTF-8 sequence starting with byte " + hex_byte(lead));
  }
  return {cp, length};
}

std::string Lexer::hex_byte(unsigned char b) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "0x%02X", static_cast<unsigned>(b));
  return buffer;
}

Token Lexer::lex_non_ascii(Token t) {
  const auto [cp, length] = decode_utf8();
  const std::string_view character = text_.substr(offset_, length);
  if (character == "°") {
    t.kind = TokenKind::degree_sign;
    t.text = "°";
  } else if (character == "π") {
    t.kind = TokenKind::identifier;
    t.text = "pi";
  } else if (auto name = greek_letter_name(character)) {
    t.kind = TokenKind::identifier;
    t.text = *name;
  } else {
    std::string hint;
    if (cp == 0x2212) hint = "; write '-'";
    if (cp == 0x00B7 || cp == 0x00D7 || cp == 0x22C5) hint = "; write '*'";
    throw SourceError(position_, "unexpected character '" + std::string(character) + "' (" +
                                     code_point_label(cp) + ")" + hint);
  }
  offset_ += length;
  ++position_.column;
  return t;
}

}  // namespace dc::expr::detail
