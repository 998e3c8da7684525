#pragma once
// one background thread that encodes frames in the order they come: rendering the next frame
// overlaps encoding this one. the queue is bounded, so a slow encoder holds the renderer back
// instead of piling up images.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

class FrameWriter {
 public:
  // encode(image, index) runs on the writer thread; an error it throws stops the writer and
  // comes back from the next push() or finish()
  using Encode = std::function<void(const Image&, long index)>;
  FrameWriter(Encode encode, int capacity);
  ~FrameWriter();  // stops the writer, dropping frames not yet written (after an error)
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // waits while the queue is full
  void push(Image image, long index);
  // waits until every pushed frame is written
  void finish();

  double encode_s() const;  // wall time spent encoding [s]
  double wait_s() const;    // wall time push() and finish() waited for the writer [s]

 private:
  struct Job {
    Image image;
    long index = 0;
  };
  void run();
  void rethrow_locked();

  Encode encode_;
  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false;  // the writer holds a job
  bool stop_ = false;
  std::exception_ptr error_;
  double encode_s_ = 0.0;
  double wait_s_ = 0.0;
  std::thread thread_;
};

}  // namespace amosclimb::render
