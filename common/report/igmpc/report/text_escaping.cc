// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/text_escaping.h"

#include <cstdint>
#include <cstdio>

namespace igmpc::report {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

/// Length of the valid UTF-8 sequence starting at text[i], or 0 if the bytes there are not one
/// (overlong forms, surrogates and values above U+10FFFF are invalid).
std::size_t validSequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  std::uint32_t code = 0;
  if ((lead & 0xE0) == 0xC0) {
    length = 2;
    code = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3;
    code = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4;
    code = lead & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  if (code == 0xFFFE || code == 0xFFFF) return 0;  // Not XML characters either.
  return length;
}

/// The code point of the valid UTF-8 sequence of `length` bytes at text[i].
std::uint32_t codePointAt(std::string_view text, std::size_t i, std::size_t length) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  if (length == 1) return byte(i);
  std::uint32_t code = byte(i) & (0xFF >> (length + 1));
  for (std::size_t k = 1; k < length; ++k) code = (code << 6) | (byte(i + k) & 0x3F);
  return code;
}

/// Code points a terminal acts on rather than shows: C1 controls, bidirectional formatting
/// characters (they reorder the text around them: "Trojan Source") and line separators.
bool invisibleControl(std::uint32_t code) {
  return (code >= 0x80 && code <= 0x9F) || code == 0x061C || code == 0x200E || code == 0x200F ||
         (code >= 0x202A && code <= 0x202E) || (code >= 0x2066 && code <= 0x2069) ||
         code == 0x2028 || code == 0x2029;
}

}  // namespace

std::string escapeForTerminal(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char escaped[16];
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<std::uint8_t>(text[i]);
    const std::size_t length = validSequenceLength(text, i);
    if (length == 0) {
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      out += escaped;
      ++i;
      continue;
    }
    const std::uint32_t code = codePointAt(text, i, length);
    if (code == '\n') {
      out += "\\n";
    } else if (code == '\r') {
      out += "\\r";
    } else if (code < 0x20 || code == 0x7F) {
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", static_cast<unsigned>(code));
      out += escaped;
    } else if (invisibleControl(code)) {
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(code));
      out += escaped;
    } else {
      out.append(text.substr(i, length));
    }
    i += length;
  }
  return out;
}

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const std::size_t length = validSequenceLength(text, i);
    if (length == 0) {
      out += kReplacement;
      ++i;
      continue;
    }
    if (length > 1) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += kReplacement;
        } else {
          out += c;
        }
    }
    ++i;
  }
  return out;
}

int codePointCount(std::string_view text) {
  int count = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = validSequenceLength(text, i);
    i += length == 0 ? 1 : length;
    ++count;
  }
  return count;
}

std::string truncateText(std::string_view text, int max_characters) {
  if (max_characters < 1 || codePointCount(text) <= max_characters) return std::string(text);
  std::string out;
  std::size_t i = 0;
  for (int kept = 0; kept < max_characters - 1 && i < text.size(); ++kept) {
    const std::size_t length = validSequenceLength(text, i);
    const std::size_t step = length == 0 ? 1 : length;
    out.append(text.substr(i, step));
    i += step;
  }
  return out + "\xE2\x80\xA6";  // U+2026 HORIZONTAL ELLIPSIS
}

}  // namespace igmpc::report
