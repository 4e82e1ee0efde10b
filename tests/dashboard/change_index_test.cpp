// The change index the web frames use to send only what changed.
#include "dashboard/state/change_index.hpp"

#include <gtest/gtest.h>

namespace tcf::dash {
namespace {

TEST(ChangeIndex, NamesEachEntryChangedAfterAVersionOnce) {
  ChangeIndex index;
  index.touch(3, 1);
  index.touch(4, 2);
  index.touch(3, 3);
  index.touch(3, 3);
  EXPECT_EQ(index.since(0), (std::vector<int>{3, 4}));
  EXPECT_EQ(index.since(2), (std::vector<int>{3}));
  EXPECT_TRUE(index.since(3).empty());
  // Many touches of few entries: the log is compacted and still answers.
  for (long v = 4; v < 1000; ++v) index.touch(static_cast<int>(v % 5), v);
  EXPECT_EQ(index.since(996), (std::vector<int>{4, 3, 2}));
  EXPECT_EQ(index.since(0).size(), 5u);
}

}  // namespace
}  // namespace tcf::dash
