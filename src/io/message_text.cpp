// quoteToken()/printable(): byte-wise escaping; valid UTF-8 is escaped too, which keeps this simple and
// the output pure ASCII (safe for JSON and every terminal).
#include "io/message_text.h"

namespace terranaut::io {
namespace {

void appendEscaped(std::string& out, std::string_view text) {
  static const char kHex[] = "0123456789abcdef";
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else if (c == '\\') {
      out += "\\\\";
    } else {
      out += "\\x";
      out.push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15]);
    }
  }
}

} // namespace

std::string quoteToken(std::string_view text, std::size_t maxBytes) {
  std::string out = "'";
  appendEscaped(out, text.substr(0, maxBytes));
  out += "'";
  if (text.size() > maxBytes)
    out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string printable(std::string_view text) {
  std::string out;
  appendEscaped(out, text);
  return out;
}

} // namespace terranaut::io
