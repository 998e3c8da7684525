#include "render/stage.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {
namespace {

struct Tagged {
  Image image;
  long index = 0;
};
using FrameWriter = Stage<Tagged>;

Tagged tagged(int tag) {
  Image img;
  img.width = 1;
  img.height = 1;
  img.rgb = {static_cast<std::uint8_t>(tag), 0, 0};
  return Tagged{img, tag};
}

TEST(Stage, WritesEveryFrameInOrder) {
  std::vector<long> seen;
  FrameWriter writer(
      [&](Tagged& t) {
        EXPECT_EQ(t.image.rgb[0], t.index % 256);
        seen.push_back(t.index);
      },
      2);
  for (int k = 0; k < 50; ++k) writer.push(tagged(k));
  writer.finish();
  ASSERT_EQ(seen.size(), 50u);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(seen[k], k);
}

// busy for at least `s` of wall time (no sleep: the job's own time is what is measured)
void busy_for(double s) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < s) {
  }
}

// work_s sums the jobs' own wall time: at least what they took, at most the wall time
// from the first push to the end of finish(); wait_s is what the caller spent held back
TEST(Stage, CountsTheJobsWorkTimeAndTheCallersWait) {
  constexpr int kJobs = 8;
  constexpr double kJobS = 0.003;
  const auto start = std::chrono::steady_clock::now();
  FrameWriter writer([](Tagged&) { busy_for(kJobS); }, 1);
  for (int k = 0; k < kJobs; ++k) writer.push(tagged(k));
  writer.finish();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(writer.work_s(), kJobs * kJobS);
  EXPECT_LE(writer.work_s(), wall_s);
  // pushing costs nothing, so with room for one job the caller waits for all but about two
  EXPECT_GE(writer.wait_s(), (kJobs - 2) * kJobS);
  EXPECT_LE(writer.wait_s(), wall_s);
}

TEST(Stage, NeverHoldsMoreThanItsCapacity) {
  std::atomic<int> pushed{0}, written{0};
  int most_ahead = 0;
  FrameWriter writer(
      [&](Tagged&) {
        most_ahead = std::max(most_ahead, pushed.load() - written.load());
        ++written;
      },
      1);
  for (int k = 0; k < 30; ++k) {
    writer.push(tagged(k));
    ++pushed;
  }
  writer.finish();
  EXPECT_EQ(written.load(), 30);
  // one in the queue, one being written, one just pushed
  EXPECT_LE(most_ahead, 3);
}

TEST(Stage, AnEncodeErrorComesBackToTheCaller) {
  FrameWriter writer(
      [](Tagged& t) {
        if (t.index == 3) throw std::runtime_error("disk full");
      },
      2);
  try {
    for (int k = 0; k < 100; ++k) writer.push(tagged(k));
    writer.finish();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
}

}  // namespace
}  // namespace amosclimb::render
