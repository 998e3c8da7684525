// libfuzzer target: the urdf loader (urdfdom behind it) on arbitrary xml
#include "amosclimb/core/error.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    amosclimb::parse_urdf(amosclimb::fuzz::text(data, size), "fuzz.urdf");
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
