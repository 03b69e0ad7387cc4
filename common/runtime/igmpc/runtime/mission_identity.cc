// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/mission_identity.h"

#include <random>

namespace igmpc::runtime {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

// Folds `part` and then its length into `hash`, so ("ab", "c") and ("a", "bc") differ.
std::uint64_t fold(std::uint64_t hash, std::string_view part) {
  for (unsigned char byte : part) hash = (hash ^ byte) * kFnvPrime;
  for (std::size_t size = part.size(), i = 0; i < sizeof size; ++i, size >>= 8) {
    hash = (hash ^ (size & 0xff)) * kFnvPrime;
  }
  return hash;
}

}  // namespace

std::uint64_t missionTag(std::string_view scenario_text, std::string_view overrides,
                         std::string_view run_id) {
  return fold(fold(fold(kFnvOffset, scenario_text), overrides), run_id);
}

std::uint64_t processInstance() {
  static const std::uint64_t instance = [] {
    std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32) ^ device();
  }();
  return instance;
}

}  // namespace igmpc::runtime
