#pragma once

#include <string>
#include <string_view>

namespace igmpc::report {

/// `text` made safe as XML/HTML character data or as a double- or single-quoted attribute value:
/// & < > " ' become entities; control characters XML 1.0 forbids (all below U+0020 except tab,
/// newline and carriage return) and bytes that are not valid UTF-8 become U+FFFD, so scenario
/// names and captions from files can never break or inject markup.
std::string escapeXml(std::string_view text);

/// `text` shortened to at most `max_characters` code points, ending in "…" when cut. Used to keep
/// legend entries and titles inside their box (the SVG has no text layout engine to rely on).
std::string truncateText(std::string_view text, int max_characters);

/// Number of UTF-8 code points in `text` (invalid bytes count one each).
int codePointCount(std::string_view text);

}  // namespace igmpc::report
