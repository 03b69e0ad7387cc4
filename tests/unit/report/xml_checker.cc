// SPDX-License-Identifier: Apache-2.0
#include "xml_checker.h"

#include <cctype>
#include <set>
#include <vector>

namespace igmpc::report::testing {
namespace {

class Checker {
 public:
  explicit Checker(const std::string& text) : text_(text) {}

  std::string run() {
    skipProlog();
    if (!error_.empty()) return error_;
    if (!startsWith("<") || startsWith("</")) return fail("expected the root element");
    element();
    if (!error_.empty()) return error_;
    skipMisc();
    if (!error_.empty()) return error_;
    if (position_ != text_.size()) return fail("content after the root element");
    return "";
  }

 private:
  std::string fail(const std::string& message) {
    if (error_.empty()) {
      error_ = message + " at offset " + std::to_string(position_) + ": \"" +
               text_.substr(position_, 40) + "\"";
    }
    return error_;
  }

  bool startsWith(const char* prefix) const {
    return text_.compare(position_, std::char_traits<char>::length(prefix), prefix) == 0;
  }

  void skipSpace() {
    while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_]))) {
      ++position_;
    }
  }

  void skipUntil(const char* terminator) {
    const std::size_t end = text_.find(terminator, position_);
    if (end == std::string::npos) {
      fail(std::string("unterminated construct, expected ") + terminator);
      position_ = text_.size();
      return;
    }
    position_ = end + std::char_traits<char>::length(terminator);
  }

  void skipMisc() {
    while (error_.empty()) {
      skipSpace();
      if (startsWith("<!--")) {
        skipUntil("-->");
      } else if (startsWith("<?")) {
        skipUntil("?>");
      } else {
        return;
      }
    }
  }

  void skipProlog() {
    skipMisc();
    if (startsWith("<!DOCTYPE")) skipUntil(">");
    skipMisc();
  }

  static bool nameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':';
  }
  static bool nameChar(char c) {
    return nameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }

  std::string name() {
    const std::size_t start = position_;
    if (position_ >= text_.size() || !nameStart(text_[position_])) {
      fail("expected a name");
      return "";
    }
    while (position_ < text_.size() && nameChar(text_[position_])) ++position_;
    return text_.substr(start, position_ - start);
  }

  /// Checks an entity reference starting at '&'.
  void entity() {
    const std::size_t end = text_.find(';', position_);
    if (end == std::string::npos || end - position_ > 12) {
      fail("'&' that does not start an entity");
      return;
    }
    const std::string body = text_.substr(position_ + 1, end - position_ - 1);
    static const std::set<std::string> named = {"amp", "lt", "gt", "quot", "apos"};
    bool ok = named.count(body) > 0;
    if (!ok && body.size() > 1 && body[0] == '#') {
      const bool hex = body[1] == 'x';
      const std::string digits = body.substr(hex ? 2 : 1);
      ok = !digits.empty();
      for (char c : digits) {
        ok = ok && (hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0
                        : std::isdigit(static_cast<unsigned char>(c)) != 0);
      }
    }
    if (!ok) {
      fail("unknown entity &" + body + ";");
      return;
    }
    position_ = end + 1;
  }

  void element() {
    std::vector<std::string> open;
    do {
      // At '<' of a start tag.
      ++position_;
      const std::string tag = name();
      if (!error_.empty()) return;
      std::set<std::string> attributes;
      while (true) {
        const std::size_t before = position_;
        skipSpace();
        if (startsWith("/>") || startsWith(">")) break;
        if (position_ == before) {
          fail("expected white space before an attribute");
          return;
        }
        const std::string attribute = name();
        if (!error_.empty()) return;
        if (!attributes.insert(attribute).second) {
          fail("duplicate attribute " + attribute);
          return;
        }
        skipSpace();
        if (!startsWith("=")) {
          fail("attribute " + attribute + " without a value");
          return;
        }
        ++position_;
        skipSpace();
        if (position_ >= text_.size() || (text_[position_] != '"' && text_[position_] != '\'')) {
          fail("unquoted value of attribute " + attribute);
          return;
        }
        const char quote = text_[position_++];
        while (position_ < text_.size() && text_[position_] != quote) {
          if (text_[position_] == '<') {
            fail("'<' inside an attribute value");
            return;
          }
          if (text_[position_] == '&') {
            entity();
            if (!error_.empty()) return;
          } else {
            ++position_;
          }
        }
        if (position_ >= text_.size()) {
          fail("unterminated attribute value");
          return;
        }
        ++position_;
      }
      if (startsWith("/>")) {
        position_ += 2;
      } else {
        ++position_;
        open.push_back(tag);
      }
      // Content until the next start tag, or the end of the root.
      while (!open.empty() && error_.empty()) {
        if (position_ >= text_.size()) {
          fail("unclosed element <" + open.back() + ">");
          return;
        }
        if (startsWith("<!--")) {
          skipUntil("-->");
        } else if (startsWith("<![CDATA[")) {
          skipUntil("]]>");
        } else if (startsWith("</")) {
          position_ += 2;
          const std::string closing = name();
          if (!error_.empty()) return;
          if (closing != open.back()) {
            fail("</" + closing + "> closes <" + open.back() + ">");
            return;
          }
          skipSpace();
          if (!startsWith(">")) {
            fail("expected '>'");
            return;
          }
          ++position_;
          open.pop_back();
        } else if (startsWith("<")) {
          break;  // A child's start tag.
        } else if (text_[position_] == '&') {
          entity();
        } else {
          ++position_;
        }
      }
    } while (!open.empty() && error_.empty());
  }

  const std::string& text_;
  std::size_t position_ = 0;
  std::string error_;
};

}  // namespace

std::string xmlWellFormednessError(const std::string& text) { return Checker(text).run(); }

}  // namespace igmpc::report::testing
