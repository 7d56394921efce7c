// Quoting untrusted text (tokens from scripts, flags, file names) for one-line error messages:
// control and non-ASCII bytes are escaped as \xNN and long text is cut, so a hostile input can
// neither flood stderr nor put raw binary on the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace terranaut::io {

inline constexpr std::size_t kMaxQuotedBytes = 48;

// 'text' with escapes, at most maxBytes input bytes shown and "..." (plus the total size) after a cut.
std::string quoteToken(std::string_view text, std::size_t maxBytes = kMaxQuotedBytes);
// The same escaping without quotes or cut (for paths the user typed, already bounded by the OS).
std::string printable(std::string_view text);

} // namespace terranaut::io
