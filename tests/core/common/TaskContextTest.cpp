#include <gtest/gtest.h>

#include <thread>

#include "core/common/Error.h"
#include "core/common/TaskContext.h"

namespace lidarscope::core {
namespace {

TEST(TaskContext, ThrottlesButAlwaysReportsTheEnds) {
  std::vector<double> seen;
  TaskContext task([&](double fraction, const std::string&) { seen.push_back(fraction); }, nullptr,
                   std::chrono::milliseconds(10000));
  task.reportProgress(0.0, "stage");
  for (int i = 1; i < 1000; ++i) {
    task.reportProgress(i / 1000.0, "stage");
  }
  task.reportProgress(1.0, "stage");
  ASSERT_EQ(seen.size(), 2U);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(TaskContext, ClampsFractions) {
  double last = -1;
  TaskContext task([&](double fraction, const std::string&) { last = fraction; }, nullptr,
                   std::chrono::milliseconds(0));
  task.reportProgress(1.5, "x");
  EXPECT_EQ(last, 1.0);
  task.reportProgress(-2, "x");
  EXPECT_EQ(last, 0.0);
}

TEST(TaskContext, CancelFromAnotherThreadIsSeen) {
  CancelToken token;
  TaskContext task({}, &token);
  EXPECT_NO_THROW(task.checkCancelled());
  std::thread canceller([&] { token.requestCancel(); });
  canceller.join();
  EXPECT_TRUE(task.isCancelled());
  EXPECT_THROW(task.checkCancelled(), CancelledError);
  EXPECT_FALSE(TaskContext::none().isCancelled());
}

}  // namespace
}  // namespace lidarscope::core
