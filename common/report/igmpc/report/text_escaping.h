// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

namespace igmpc::report {

/// `text` made safe as XML/HTML character data or as a double- or single-quoted attribute value:
/// & < > " ' become entities; control characters XML 1.0 forbids (all below U+0020 except tab,
/// newline and carriage return) and bytes that are not valid UTF-8 become U+FFFD, so scenario
/// names and captions from files can never break or inject markup.
std::string escapeXml(std::string_view text);

/// `text` made safe to print on a terminal or in a log line, for messages that quote what a user
/// gave (a path, a value, a file's bytes): every control character (C0, DEL, C1), every
/// bidirectional formatting character (U+061C, U+200E, U+200F, U+202A-U+202E, U+2066-U+2069),
/// the line and paragraph separators U+2028 and U+2029, and every byte that is not valid UTF-8
/// become visible escapes ("\n", "\r", "\x01", "\u202e"), so echoed text can neither break
/// a one-line message, nor reorder what a terminal shows, nor send it escape sequences. Other
/// text, backslashes included, is unchanged, so escaping twice changes nothing more.
std::string escapeForTerminal(std::string_view text);

/// `text` shortened to at most `max_characters` code points, ending in "…" when cut. Used to keep
/// legend entries and titles inside their box (the SVG has no text layout engine to rely on).
std::string truncateText(std::string_view text, int max_characters);

/// Number of UTF-8 code points in `text` (invalid bytes count one each).
int codePointCount(std::string_view text);

}  // namespace igmpc::report
