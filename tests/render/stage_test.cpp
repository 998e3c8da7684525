#include "render/stage.hpp"

#include <gtest/gtest.h>

#include <atomic>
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
  EXPECT_GE(writer.work_s(), 0.0);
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
