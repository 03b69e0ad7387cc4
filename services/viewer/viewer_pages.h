// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string_view>

namespace igmpc::viewer {

/// A file of the page, built into the binary from services/viewer/web/.
struct ViewerPage {
  std::string_view content_type;
  std::string_view body;
};

/// The page file served at `target` ("/" or "/index.html", "/viewer.js"); none for others.
std::optional<ViewerPage> viewerPage(std::string_view target);

}  // namespace igmpc::viewer
