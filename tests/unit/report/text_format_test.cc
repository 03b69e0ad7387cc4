// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "igmpc/core/error.h"
#include "igmpc/report/number_format.h"
#include "igmpc/report/text_escaping.h"
#include "xml_checker.h"

namespace igmpc::report {
namespace {

TEST(EscapeXml, ReplacesEveryMarkupCharacter) {
  EXPECT_EQ(escapeXml("<script>alert(\"x\" & 'y')</script>"),
            "&lt;script&gt;alert(&quot;x&quot; &amp; &#39;y&#39;)&lt;/script&gt;");
}

TEST(EscapeXml, KeepsValidUtf8AndReplacesInvalidBytesAndControls) {
  EXPECT_EQ(escapeXml("\xCF\x83 = 2 m"), "\xCF\x83 = 2 m");  // "σ = 2 m"
  EXPECT_EQ(escapeXml(std::string("a\x01"
                                  "b\xFF"
                                  "c",
                                  5)),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD"
            "c");
  EXPECT_EQ(escapeXml("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // Overlong '/'.
  EXPECT_EQ(escapeXml("tab\tand\nnewline"), "tab\tand\nnewline");
}

TEST(EscapeXml, EscapedTextIsWellFormedInsideAnElement) {
  const std::string nasty = "</svg><x a=\"&bogus;\">\x02\xFE";
  const std::string document =
      "<root a=\"" + escapeXml(nasty) + "\">" + escapeXml(nasty) + "</root>";
  EXPECT_EQ(testing::xmlWellFormednessError(document), "");
}

TEST(EscapeForTerminal, ShowsControlAndBidiCharactersAndBadBytesAsEscapes) {
  EXPECT_EQ(escapeForTerminal("two\nlines\r\x1b[31m\x7f"), "two\\nlines\\r\\x1b[31m\\x7f");
  // U+202E RIGHT-TO-LEFT OVERRIDE, U+2066 LEFT-TO-RIGHT ISOLATE, U+200F RIGHT-TO-LEFT MARK, U+0085
  // NEXT LINE (C1), U+2028 LINE SEPARATOR.
  EXPECT_EQ(escapeForTerminal("a\xE2\x80\xAE"
                              "b\xE2\x81\xA6"
                              "c\xE2\x80\x8F"
                              "d\xC2\x85"
                              "e\xE2\x80\xA8"),
            "a\\u202eb\\u2066c\\u200fd\\u0085e\\u2028");
  EXPECT_EQ(escapeForTerminal(std::string("nul\0\xFF\xC0\xAF", 7)), "nul\\x00\\xff\\xc0\\xaf");
}

TEST(EscapeForTerminal, KeepsPrintableTextAndIsIdempotent) {
  const std::string text = "\xCF\x83 = 2 m, path C:\\dir \"quoted\" \xE2\x80\xA6";  // σ, …
  EXPECT_EQ(escapeForTerminal(text), text);
  const std::string nasty = "x\xE2\x80\xAEy\n\x01";
  EXPECT_EQ(escapeForTerminal(escapeForTerminal(nasty)), escapeForTerminal(nasty));
}

TEST(TruncateText, CutsAtCodePointsAndMarksTheCut) {
  EXPECT_EQ(truncateText("short", 10), "short");
  EXPECT_EQ(truncateText("abcdefghij", 5), "abcd\u2026");
  EXPECT_EQ(truncateText("\u03C3\u03C3\u03C3\u03C3", 3), "\u03C3\u03C3\u2026");
  EXPECT_EQ(codePointCount("\u03C3x"), 2);
}

TEST(FormatNumber, UsesSignificantDigitsWithoutNoise) {
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(formatNumber(1234.5678), "1235");
  EXPECT_EQ(formatNumber(12.5), "12.5");
  EXPECT_EQ(formatNumber(0.00123456), "0.001235");
  EXPECT_EQ(formatNumber(1.5e-7), "1.5e-7");
  EXPECT_EQ(formatNumber(2.5e9, 3), "2.5e9");
  EXPECT_EQ(formatNumber(999999.7), "1e6");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(std::nan("")), "NaN");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_THROW(formatNumber(1.0, 0), InvalidArgument);
}

TEST(FormatTick, ShowsJustEnoughDecimalsForTheStep) {
  EXPECT_EQ(formatTick(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(formatTick(-40.0, 20.0), "-40");
  EXPECT_EQ(formatTick(2.5, 0.5), "2.5");
  EXPECT_EQ(formatTick(1e-17, 0.2), "0");
  EXPECT_EQ(formatTick(3e6, 1e6), "3e6");
}

TEST(SvgNumber, PrintsAtMostTwoDecimals) {
  EXPECT_EQ(svgNumber(12.3456), "12.35");
  EXPECT_EQ(svgNumber(10.0), "10");
  EXPECT_EQ(svgNumber(-0.001), "0");
}

TEST(PowerOfTenLabel, UsesSuperscripts) {
  EXPECT_EQ(powerOfTenLabel(3), "10\u00B3");
  EXPECT_EQ(powerOfTenLabel(-12), "10\u207B\u00B9\u00B2");
  EXPECT_EQ(powerOfTenLabel(0), "10\u2070");
}

TEST(XmlChecker, RejectsMalformedMarkup) {
  using testing::xmlWellFormednessError;
  EXPECT_EQ(xmlWellFormednessError("<?xml version=\"1.0\"?><!DOCTYPE x><a b='1'><c/>t&amp;</a>"),
            "");
  EXPECT_NE(xmlWellFormednessError("<a><b></a></b>"), "");
  EXPECT_NE(xmlWellFormednessError("<a>x & y</a>"), "");
  EXPECT_NE(xmlWellFormednessError("<a b=1/>"), "");
  EXPECT_NE(xmlWellFormednessError("<a b=\"1\" b=\"2\"/>"), "");
  EXPECT_NE(xmlWellFormednessError("<a>&nbsp;</a>"), "");
  EXPECT_NE(xmlWellFormednessError("<a/><b/>"), "");
  EXPECT_NE(xmlWellFormednessError("<a>"), "");
  EXPECT_NE(xmlWellFormednessError("<a b=\"<\"/>"), "");
}

}  // namespace
}  // namespace igmpc::report
