#pragma once
// the only door to ffmpeg: a child process reading raw rgb24 frames on its stdin and
// encoding them into a video file, so no frame touches the disk.
#include <sys/types.h>

#include <string>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

class VideoPipe {
 public:
  // starts ffmpeg (found on PATH); throws amosclimb::Error when it cannot
  VideoPipe(const std::string& path, int width, int height, double fps);
  ~VideoPipe();  // closes the pipe and waits for ffmpeg if close() was not called
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  // one frame of the size given; throws amosclimb::Error when ffmpeg stopped reading. call it
  // from a thread that blocks SIGPIPE (the frame writer's), so a dead ffmpeg is an error here
  void write(const Image& image);
  // ends the stream and waits; throws amosclimb::Error when ffmpeg failed
  void close();

 private:
  int wait();  // ffmpeg's exit status, -1 when it died of a signal

  std::string path_;
  int width_, height_;
  int fd_ = -1;  // our end of ffmpeg's stdin
  pid_t pid_ = -1;
};

}  // namespace amosclimb::render
