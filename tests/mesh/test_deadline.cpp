// The whole-run time limit as a point in time (mesh/deadline.h).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "mesh/deadline.h"

using namespace hexsweep;

TEST(Deadline, NoneNeverExpires) {
  for (const Deadline& d : {Deadline(), Deadline::in_seconds(0), Deadline::in_seconds(-3)}) {
    EXPECT_FALSE(d.set());
    EXPECT_FALSE(d.expired());
    EXPECT_TRUE(std::isinf(d.remaining()));
    EXPECT_FALSE(d.share(0.5).set());
  }
}

TEST(Deadline, ExpiresAndSharesTheTimeLeft) {
  const Deadline d = Deadline::in_seconds(0.2);
  EXPECT_TRUE(d.set());
  EXPECT_EQ(d.limit(), 0.2);
  EXPECT_FALSE(d.expired());
  EXPECT_LE(d.remaining(), 0.2);
  const Deadline half = d.share(0.5);
  EXPECT_EQ(half.limit(), 0.2);  // messages name the whole limit
  EXPECT_EQ(d.span(), 0.2);
  EXPECT_LE(half.span(), 0.1 + 1e-9);
  EXPECT_GT(half.span(), 0.09);
  EXPECT_LE(half.remaining(), 0.1 + 1e-9);
  EXPECT_GT(half.remaining(), 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  EXPECT_TRUE(half.expired());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(d.expired());
  EXPECT_EQ(d.remaining(), 0.0);
  EXPECT_TRUE(d.share(1).expired());
}

TEST(Deadline, EarlierKeepsTimeForWhatFollows) {
  EXPECT_FALSE(Deadline().earlier(5).set());
  const Deadline d = Deadline::in_seconds(100);
  const Deadline e = d.earlier(30);
  EXPECT_EQ(e.limit(), 100);
  EXPECT_LE(e.remaining(), 70 + 1e-6);
  EXPECT_GT(e.remaining(), 69);
  EXPECT_LE(e.remaining(), d.remaining() - 30 + 1e-6);
  // More than is left: it has come already, never lies in the past of `now`.
  const Deadline gone = d.earlier(1000);
  EXPECT_TRUE(gone.expired());
  EXPECT_EQ(gone.span(), 0.0);
  EXPECT_FALSE(d.expired());
}
