#pragma once
// Error messages quote their input (a JSON parser's last token, a file's bytes, a library's
// multi-line report); printed as they are, a cut file can produce an error of 200 KB or raw bytes
// that garble the terminal. printable_line makes any text one printable line of bounded length:
// line breaks and tabs become spaces, other control characters and bytes that are not UTF-8
// become \xNN, and text beyond `max_bytes` is cut at a character boundary and marked "...".
#include <cstddef>
#include <string>
#include <string_view>

namespace specula {

inline constexpr std::size_t kMaxErrorLineBytes = 400;

std::string printable_line(std::string_view text, std::size_t max_bytes = kMaxErrorLineBytes);

// Length of the UTF-8 sequence starting at text[at] (RFC 3629: no overlong forms, no UTF-16
// surrogates, nothing above U+10FFFF), or 0 when the bytes there are not UTF-8.
std::size_t utf8_sequence_length(std::string_view text, std::size_t at);

}  // namespace specula
