// the writer thread and its bounded queue.
#include "frame_writer.hpp"

#include <pthread.h>

#include <chrono>
#include <csignal>

namespace amosclimb::render {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

FrameWriter::FrameWriter(Encode encode, int capacity)
    : encode_(std::move(encode)), capacity_(capacity > 0 ? capacity : 1) {
  thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void FrameWriter::push(Image image, long index) {
  const auto start = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  wait_s_ += seconds_since(start);
  rethrow_locked();
  queue_.push_back(Job{std::move(image), index});
  lock.unlock();
  changed_.notify_all();
}

void FrameWriter::finish() {
  const auto start = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  wait_s_ += seconds_since(start);
  rethrow_locked();
}

double FrameWriter::encode_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return encode_s_;
}

double FrameWriter::wait_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return wait_s_;
}

void FrameWriter::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

// takes the oldest job, encodes it unlocked, until stopped or an encode fails. sigpipe is
// blocked here, so writing into a pipe whose reader died fails instead of ending the process
void FrameWriter::run() {
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();
    const auto start = Clock::now();
    std::exception_ptr error;
    try {
      encode_(job.image, job.index);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    encode_s_ += seconds_since(start);
    busy_ = false;
    if (error) error_ = error;
    changed_.notify_all();
    if (error_) return;
  }
}

}  // namespace amosclimb::render
