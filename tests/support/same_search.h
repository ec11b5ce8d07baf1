#pragma once
// Two searches that must be the same search: the same outcome, path and cost, and the same
// work on the way (expansions, pushes, edge checks).

#include <gtest/gtest.h>

#include "mpm/search/search_result.h"

namespace mpm::test {

inline void expectSameSearch(const SearchResult& a, const SearchResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  EXPECT_EQ(a.stats.generated, b.stats.generated);
  EXPECT_EQ(a.stats.edge_evaluations, b.stats.edge_evaluations);
}

}  // namespace mpm::test
