// TextCursor: a forward scanner over a text buffer for the ascii mesh formats
// (OBJ, OFF, ascii PLY). Numbers are parsed in place with std::from_chars: no
// iostream, no allocation per token. It counts lines for error messages.
#pragma once
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace ninety {

struct TextCursor {
  const char* p;
  const char* end;
  std::size_t line = 1;

  // out_of_range: a well-formed number too large for a double (1e999);
  // only parse_double returns it.
  enum class Parse { ok, missing, malformed, out_of_range };

  TextCursor(const char* data, std::size_t size) : p(data), end(data + size) {}

  bool done() const { return p >= end; }

  static bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }
  static bool is_space(char c) { return is_blank(c) || c == '\n'; }

  // Skips spaces and tabs (and the '\r' of CRLF) but stays on this line.
  void skip_blanks() {
    while (p < end && is_blank(*p)) ++p;
  }

  // True at the end of the line, the end of the buffer, or a '#' comment.
  bool at_line_end() {
    skip_blanks();
    return p >= end || *p == '\n' || *p == '#';
  }

  // Moves to the start of the next line.
  void next_line() {
    if (p < end && *p == '\n') {  // the usual case after a parsed line
      ++p;
      ++line;
      return;
    }
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (nl) {
      p = static_cast<const char*>(nl) + 1;
      ++line;
    } else {
      p = end;
    }
  }

  // Skips whitespace including newlines (counting them) and '#' comments:
  // for formats where tokens, not lines, carry the structure.
  void skip_space_and_comments() {
    for (;;) {
      while (p < end && is_space(*p)) {
        if (*p == '\n') ++line;
        ++p;
      }
      if (p < end && *p == '#') {
        next_line();
        continue;
      }
      return;
    }
  }

  // The next whitespace-delimited token on this line (empty at line end).
  std::string_view token() {
    skip_blanks();
    const char* start = p;
    while (p < end && !is_space(*p)) ++p;
    return std::string_view(start, static_cast<std::size_t>(p - start));
  }

  // The token at p without consuming it, for error messages.
  std::string peek_token() const {
    const char* q = p;
    while (q < end && !is_space(*q)) ++q;
    std::string t(p, static_cast<std::size_t>(q - p));
    if (t.size() > 40) t = t.substr(0, 40) + "...";
    return t;
  }

  // A number must end at whitespace, the end of the buffer, or one of
  // `stops` (OBJ's '/' in "3/1/2").
  bool at_token_boundary(const char* q, const char* stops) const {
    return q >= end || is_space(*q) || (stops && *q && std::strchr(stops, *q));
  }

  // Parses a double at the cursor on this line. from_chars also accepts
  // "nan" and "inf"; callers check finiteness to name that error properly.
  // A number too small for a double (1e-999) reads as zero of its sign, the
  // nearest double, as strtod has it; one too large is out_of_range.
  Parse parse_double(double& value) {
    if (at_line_end()) return Parse::missing;
    const char* q = p;
    // from_chars rejects a leading '+', but files have them.
    if (*q == '+' && ++q < end && *q == '-') return Parse::malformed;
    const auto [ptr, ec] = std::from_chars(q, end, value);
    if (!at_token_boundary(ptr, nullptr)) return Parse::malformed;
    if (ec == std::errc::result_out_of_range) {
      if (too_large(q, ptr)) return Parse::out_of_range;
      value = *q == '-' ? -0.0 : 0.0;
    } else if (ec != std::errc()) {
      return Parse::malformed;
    }
    p = ptr;
    return Parse::ok;
  }

  // For a decimal number [q, last) that from_chars found out of range:
  // whether it is too large (rather than too small). Its magnitude is about
  // 10^(digits before the point, or minus the zeros after it, plus the
  // exponent), far from 10^0 either way.
  static bool too_large(const char* q, const char* last) {
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (q < last && *q == '-') ++q;
    int64_t scale = 0;  // integer digits after leading zeros, or -(leading fraction zeros)
    bool nonzero = false;
    for (; q < last && digit(*q); ++q)
      if (nonzero || *q != '0') nonzero = true, ++scale;
    if (q < last && *q == '.')
      for (++q; q < last && digit(*q); ++q)
        if (!nonzero) {
          if (*q != '0')
            nonzero = true;
          else
            --scale;
        }
    int64_t exponent = 0;
    if (q < last && (*q == 'e' || *q == 'E')) {
      ++q;
      const bool negative = q < last && *q == '-';
      if (q < last && (*q == '-' || *q == '+')) ++q;
      for (; q < last && digit(*q); ++q)
        if (exponent < 1000000000) exponent = exponent * 10 + (*q - '0');
      if (negative) exponent = -exponent;
    }
    return scale + exponent > 0;
  }

  // Parses a 64-bit integer at the cursor on this line, the number ending at
  // whitespace or one of `stops`.
  Parse parse_int(int64_t& value, const char* stops = nullptr) {
    if (at_line_end()) return Parse::missing;
    const char* q = p;
    if (*q == '+' && ++q < end && *q == '-') return Parse::malformed;
    const auto [ptr, ec] = std::from_chars(q, end, value);
    if (ec != std::errc() || !at_token_boundary(ptr, stops)) return Parse::malformed;
    p = ptr;
    return Parse::ok;
  }
};

}  // namespace ninety
