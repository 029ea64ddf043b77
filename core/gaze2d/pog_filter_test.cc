#include "core/gaze2d/pog_filter.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

TEST(PogFilter, AveragesTheLastNWithinAFixation) {
  PogFilter f({4, 50.0});
  const std::vector<double> xs = {100, 104, 96, 102, 98, 106};
  std::vector<Eigen::Vector2d> out;
  for (double x : xs) out.push_back(*f.Update(Eigen::Vector2d(x, 200)));
  EXPECT_DOUBLE_EQ(out[0].x(), 100);  // window filling
  EXPECT_DOUBLE_EQ(out[2].x(), (100 + 104 + 96) / 3.0);
  EXPECT_DOUBLE_EQ(out[3].x(), (100 + 104 + 96 + 102) / 4.0);
  EXPECT_DOUBLE_EQ(out[5].x(), (96 + 102 + 98 + 106) / 4.0);  // sliding, n = 4
  EXPECT_EQ(f.reset_count(), 0);
}

TEST(PogFilter, ResetsOnASaccadeEq328) {
  PogFilter f({5, 50.0});
  for (int i = 0; i < 10; ++i) f.Update(Eigen::Vector2d(100 + (i % 2), 100));
  // Saccade to (300, 150): farther than thres_POG from the filtered value -> raw POG returned.
  const auto jump = f.Update(Eigen::Vector2d(300, 150));
  ASSERT_TRUE(jump);
  EXPECT_EQ(*jump, Eigen::Vector2d(300, 150));
  EXPECT_EQ(f.reset_count(), 1);
  EXPECT_EQ(f.window_fill(), 1);
  // The next samples average only the new fixation, none of the old one.
  const auto next = f.Update(Eigen::Vector2d(304, 150));
  EXPECT_DOUBLE_EQ(next->x(), 302);
  // A jump just under the threshold is averaged, not reset.
  const auto near = f.Update(Eigen::Vector2d(302 + 49, 150));
  EXPECT_EQ(f.reset_count(), 1);
  EXPECT_DOUBLE_EQ(near->x(), (300 + 304 + 351) / 3.0);
}

TEST(PogFilter, WithoutResetASaccadeWouldBeSmeared) {
  // The reason for the clause: with a huge threshold the output lags the saccade.
  PogFilter plain({5, 1e9}), reset({5, 50.0});
  for (int i = 0; i < 10; ++i) {
    plain.Update(Eigen::Vector2d(100, 100));
    reset.Update(Eigen::Vector2d(100, 100));
  }
  EXPECT_NEAR(plain.Update(Eigen::Vector2d(300, 100))->x(), 140, 1e-12);
  EXPECT_NEAR(reset.Update(Eigen::Vector2d(300, 100))->x(), 300, 1e-12);
}

TEST(PogFilter, MissingSamplesPassThroughWithoutChangingTheWindow) {
  PogFilter f({3, 50.0});
  f.Update(Eigen::Vector2d(10, 10));
  f.Update(Eigen::Vector2d(20, 10));
  EXPECT_FALSE(f.Update(std::nullopt));
  EXPECT_EQ(f.window_fill(), 2);
  EXPECT_DOUBLE_EQ(f.Update(Eigen::Vector2d(30, 10))->x(), 20);
  EXPECT_THROW(PogFilter({0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje
