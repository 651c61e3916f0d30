#pragma once
// Text from a user's input, as ccsim checks it and echoes it in messages: UTF-8 as RFC 3629 has it (no overlong
// forms, no surrogates, nothing past U+10FFFF), and a printable form of any bytes.
#include <cstddef>
#include <limits>
#include <string>

namespace ccsim::scenario {

// The length of the valid UTF-8 sequence at s[i] (1 to 4), or 0 where none starts there.
std::size_t utf8SequenceLength(const std::string& s, std::size_t i);
bool validUtf8(const std::string& s);

// `s` for a message: control characters (U+0000–U+001F, U+007F) and bytes that are not valid UTF-8 as \xNN; at most
// max_chars characters, then "... (N bytes)" with the whole length (a 20 MB value is not copied to the terminal).
std::string printable(const std::string& s, std::size_t max_chars = std::numeric_limits<std::size_t>::max());

// printable(s, 80) in single quotes, the cut note after them: how the scenario's checks echo a value.
std::string quoted(const std::string& s);

}  // namespace ccsim::scenario
