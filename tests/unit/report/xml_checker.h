// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc::report::testing {

/// "" if `text` is a well-formed XML document (one root element, balanced and properly nested
/// tags, quoted and unique attributes, only XML's own or numeric entities, no stray '<' or '&'),
/// else a message saying what is wrong and where. Accepts an XML declaration, a DOCTYPE and
/// comments before the root. Enough to prove our SVG and HTML parse as XML.
std::string xmlWellFormednessError(const std::string& text);

}  // namespace igmpc::report::testing
