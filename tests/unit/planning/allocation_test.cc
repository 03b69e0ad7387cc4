// SPDX-License-Identifier: Apache-2.0
// Expanding and bounding nodes must not touch the heap: the search's inner loop reuses its nodes.
// The global operator new is replaced for this test binary to count allocations; a geolocation
// node holds only std::vector storage (fixed-size Eigen types inside), so this counts them all.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "igmpc/planning/geolocation_prediction.h"
#include "planning_test_instances.h"

namespace {
std::atomic<long> allocation_count{0};
}  // namespace

void* operator new(std::size_t size) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's buffer uses them): the standard library's own call the
// replaced operator new above, but AddressSanitizer's do not, and their memory then reached the
// replaced operator delete (an alloc-dealloc mismatch in every test of this binary).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete(void* memory, const std::nothrow_t&) noexcept { std::free(memory); }

namespace igmpc {
namespace {

TEST(SearchAllocation, ExpandingAndBoundingReuseTheNodes) {
  std::mt19937_64 random(10);
  const auto problem = testing::randomGeolocationInstance(random, 2, 3);
  const auto tables = problem.searchTables(3, 1);
  GeolocationPrediction::Node child = problem.root(), grandchild = problem.root(),
                              by_node = problem.root();
  const std::vector<double> joint = {problem.options(0)[1], problem.options(1)[2]};
  int expanded = 0;
  int feasible_first = -1;
  const long before = allocation_count.load();
  for (int round = 0; round < 100; ++round) {
    for (int a = 0; a < 9; ++a) {
      const int first[2] = {a / 3, a % 3};
      if (!tables.expand(problem.root(), 0, first, &child)) continue;
      feasible_first = a;
      volatile double bound = tables.upperBound(child, 1, first);
      (void)bound;
      for (int b = 0; b < 9; ++b) {
        const int second[2] = {first[0] * 3 + b / 3, first[1] * 3 + b % 3};
        if (!tables.expand(child, 1, second, &grandchild)) continue;
        volatile double score = problem.score(grandchild);
        (void)score;
        ++expanded;
      }
    }
    problem.expand(problem.root(), joint, 2, &by_node);
  }
  EXPECT_EQ(allocation_count.load() - before, 0);
  EXPECT_GT(expanded, 100);
  // The counter sees what a fresh node would cost.
  const long fresh_before = allocation_count.load();
  ASSERT_GE(feasible_first, 0);
  GeolocationPrediction::Node fresh;
  const int first[2] = {feasible_first / 3, feasible_first % 3};
  ASSERT_TRUE(tables.expand(problem.root(), 0, first, &fresh));
  EXPECT_GT(allocation_count.load() - fresh_before, 0);
}

}  // namespace
}  // namespace igmpc
