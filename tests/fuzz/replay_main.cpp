// the fuzz targets without libfuzzer: each file named on the command line (or in a folder named
// there) goes through the target once. the test suite runs the committed corpus and every input
// that once crashed, so a fixed crash stays fixed in builds without clang.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  int inputs = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p = argv[i];
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) inputs += run_file(e.path());
    } else {
      inputs += run_file(p);
    }
  }
  std::printf("%d inputs, none crashed\n", inputs);
  return inputs > 0 ? 0 : 1;
}
