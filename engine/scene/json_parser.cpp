// A recursive-descent JSON reader that records the position of every value (json_parser.h).
#include "scene/json_parser.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/printable_line.h"

namespace specula::scene {

namespace {

// Scene files nest about six levels deep; the limit only keeps a hostile file from exhausting
// the stack through recursion.
constexpr int kMaxNestingDepth = 128;

// Exponents beyond this are already far outside a double's range (±308 decimal digits); clamping
// while reading the digits keeps the arithmetic from overflowing.
constexpr long kExponentClamp = 100000;

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u; }

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  JsonValue document() {
    // RFC 8259 lets a parser ignore a byte-order mark; it is not part of the first line's columns.
    if (text_.substr(0, kByteOrderMark.size()) == kByteOrderMark) at_ = line_start_ = kByteOrderMark.size();
    check_utf8();
    skip_whitespace();
    JsonValue root = value(0);
    skip_whitespace();
    if (at_ < text_.size()) fail("unexpected text after the top-level value");
    return root;
  }

 private:
  TextPosition position_at(std::size_t offset) const { return {line_, column_of(line_start_, offset)}; }

  // 1-based: characters (not bytes) from the start of the line to `offset`.
  int column_of(std::size_t line_start, std::size_t offset) const {
    int column = 1;
    for (std::size_t i = line_start; i < offset; ++i)
      if (!is_continuation_byte(text_[i])) ++column;
    return column;
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(position_at(at_), what); }

  // JSON text is UTF-8 (RFC 8259 section 8.1): the first byte that is not is reported where it is.
  void check_utf8() {
    std::size_t line_start = at_;
    int line = 1;
    for (std::size_t i = at_; i < text_.size();) {
      const std::size_t length = utf8_sequence_length(text_, i);
      if (length == 0)
        fail_at({line, column_of(line_start, i)}, fmt::format("invalid UTF-8 (byte 0x{:02X}); a scene file must be UTF-8",
                                                            static_cast<unsigned char>(text_[i])));
      if (text_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
      i += length;
    }
  }

  // The character at the reader's position, for messages: itself when it is printable ASCII, else
  // its code point (the text is valid UTF-8 by now).
  std::string character_here() const {
    const unsigned char c = static_cast<unsigned char>(text_[at_]);
    if (c > 0x20 && c < 0x7F) return fmt::format("'{}'", char(c));
    const std::size_t length = utf8_sequence_length(text_, at_);
    std::uint32_t code = length == 1 ? c : c & (0x7Fu >> length);
    for (std::size_t i = 1; i < length; ++i) code = (code << 6) | (static_cast<unsigned char>(text_[at_ + i]) & 0x3Fu);
    return fmt::format("U+{:04X}", code);
  }

  [[noreturn]] void fail_at(TextPosition p, const std::string& what) const {
    std::string pointer;
    for (const auto& segment : path_) pointer += "/" + segment;
    throw InputError(fmt::format("{}:{}:{}", file_, p.line, p.column),
                     fmt::format("{}: malformed JSON: {}", pointer.empty() ? "/" : pointer, what));
  }

  bool at_end() const { return at_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[at_]; }

  void skip_whitespace() {
    while (!at_end()) {
      const char c = text_[at_];
      if (c == '\n') {
        ++line_;
        line_start_ = at_ + 1;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++at_;
    }
  }

  void expect(char c, const char* context) {
    if (peek() != c) fail(fmt::format("expected '{}' {}", c, context));
    ++at_;
  }

  JsonValue value(int depth) {
    if (depth > kMaxNestingDepth) fail(fmt::format("nested deeper than {} levels", kMaxNestingDepth));
    JsonValue v;
    v.position = position_at(at_);
    if (at_end()) fail("unexpected end of file, expected a value");
    const char c = peek();
    if (c == '{') {
      v.kind = JsonValue::Kind::Object;
      object(v, depth);
    } else if (c == '[') {
      v.kind = JsonValue::Kind::Array;
      array(v, depth);
    } else if (c == '"') {
      v.kind = JsonValue::Kind::String;
      v.string = string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind = JsonValue::Kind::Number;
      v.number = number();
    } else if (literal("true")) {
      v.kind = JsonValue::Kind::Bool;
      v.boolean = true;
    } else if (literal("false")) {
      v.kind = JsonValue::Kind::Bool;
    } else if (literal("null")) {
      v.kind = JsonValue::Kind::Null;
    } else {
      fail(fmt::format("unexpected character {}, expected a value", character_here()));
    }
    return v;
  }

  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  void object(JsonValue& v, int depth) {
    ++at_;  // '{'
    skip_whitespace();
    if (peek() == '}') {
      ++at_;
      return;
    }
    while (true) {
      skip_whitespace();
      if (peek() != '"') fail("expected a string key");
      JsonMember member;
      member.key_position = position_at(at_);
      member.key = string();
      for (const auto& other : v.members)
        if (other.key == member.key)
          fail_at(member.key_position, fmt::format("duplicate key \"{}\" (first at line {}, column {})", member.key,
                           other.key_position.line, other.key_position.column));
      skip_whitespace();
      expect(':', "after an object key");
      skip_whitespace();
      path_.push_back(json_pointer_child("", member.key).substr(1));
      member.value = value(depth + 1);
      path_.pop_back();
      v.members.push_back(std::move(member));
      skip_whitespace();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expect('}', "or ',' after an object member");
      return;
    }
  }

  void array(JsonValue& v, int depth) {
    ++at_;  // '['
    skip_whitespace();
    if (peek() == ']') {
      ++at_;
      return;
    }
    while (true) {
      skip_whitespace();
      path_.push_back(std::to_string(v.elements.size()));
      v.elements.push_back(value(depth + 1));
      path_.pop_back();
      skip_whitespace();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expect(']', "or ',' after an array element");
      return;
    }
  }

  std::uint32_t hex4() {
    std::uint32_t code = 0;
    for (int i = 0; i < 4; ++i, ++at_) {
      const char c = peek();
      code <<= 4;
      if (c >= '0' && c <= '9') code |= static_cast<std::uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f') code |= static_cast<std::uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') code |= static_cast<std::uint32_t>(c - 'A' + 10);
      else fail("expected four hex digits after \\u");
    }
    return code;
  }

  static void append_utf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::uint32_t escaped_code_point() {
    std::uint32_t code = hex4();
    if (code >= 0xD800 && code <= 0xDBFF) {  // a UTF-16 high surrogate needs its low half
      if (text_.substr(at_, 2) != "\\u") fail("unpaired UTF-16 surrogate in \\u escape");
      at_ += 2;
      const std::uint32_t low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) fail("unpaired UTF-16 surrogate in \\u escape");
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    } else if (code >= 0xDC00 && code <= 0xDFFF) {
      fail("unpaired UTF-16 surrogate in \\u escape");
    }
    return code;
  }

  std::string string() {
    ++at_;  // '"'
    std::string out;
    while (true) {
      if (at_end()) fail("unterminated string");
      const char c = text_[at_];
      if (c == '"') {
        ++at_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string (escape it)");
      if (c != '\\') {
        out += c;
        ++at_;
        continue;
      }
      ++at_;
      const char e = peek();
      ++at_;
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': append_utf8(out, escaped_code_point()); break;
        default: --at_; fail("invalid escape sequence in a string");
      }
    }
  }

  std::size_t digits() {
    const std::size_t start = at_;
    while (peek() >= '0' && peek() <= '9') ++at_;
    return at_ - start;
  }

  double number() {
    const std::size_t start = at_;
    if (peek() == '-') ++at_;
    const std::size_t int_start = at_;
    if (peek() == '0') {
      ++at_;
    } else if (digits() == 0) {
      fail("expected a digit");
    }
    const std::string_view int_digits = text_.substr(int_start, at_ - int_start);
    std::string_view frac_digits;
    if (peek() == '.') {
      ++at_;
      const std::size_t frac_start = at_;
      if (digits() == 0) fail("expected a digit after the decimal point");
      frac_digits = text_.substr(frac_start, at_ - frac_start);
    }
    long exponent = 0;
    if (peek() == 'e' || peek() == 'E') {
      ++at_;
      bool negative = false;
      if (peek() == '+' || peek() == '-') negative = text_[at_++] == '-';
      if (peek() < '0' || peek() > '9') fail("expected a digit in the exponent");
      while (peek() >= '0' && peek() <= '9') {
        if (exponent < kExponentClamp) exponent = exponent * 10 + (text_[at_] - '0');
        ++at_;
      }
      if (negative) exponent = -exponent;
    }
    const std::string_view literal_text = text_.substr(start, at_ - start);
    double result = 0.0;
    const auto [end, ec] = std::from_chars(literal_text.data(), literal_text.data() + literal_text.size(), result);
    if (ec == std::errc::result_out_of_range) {
      // Overflow becomes ±inf (the scene reader then reports a non-finite value); underflow
      // becomes ±0, as IEEE rounding would give.
      const bool negative = literal_text.front() == '-';
      const bool overflow = decimal_magnitude(int_digits, frac_digits, exponent) > 0;
      const double magnitude = overflow ? std::numeric_limits<double>::infinity() : 0.0;
      return negative ? -magnitude : magnitude;
    }
    if (ec != std::errc() || end != literal_text.data() + literal_text.size()) fail("invalid number");
    return result;
  }

  // The decimal exponent of the first significant digit: 0 for 1.5, 2 for 123, -3 for 0.001.
  static long decimal_magnitude(std::string_view int_digits, std::string_view frac_digits, long exponent) {
    const auto first = int_digits.find_first_not_of('0');
    if (first != std::string_view::npos) return static_cast<long>(int_digits.size() - first) - 1 + exponent;
    const auto first_frac = frac_digits.find_first_not_of('0');
    const long position = first_frac == std::string_view::npos ? 0 : -static_cast<long>(first_frac) - 1;
    return position + exponent;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t at_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
  std::vector<std::string> path_;  // pointer segments of the value being read, for messages
};

}  // namespace

JsonValue parse_json_with_positions(std::string_view text, const std::string& file) {
  return Reader(text, file).document();
}

}  // namespace specula::scene
