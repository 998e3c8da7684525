// tampered trial records and summaries: every number that lands in an integer is checked
#include <gtest/gtest.h>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/results.hpp"

namespace amosclimb {
namespace {

std::string record(const std::string& index, const std::string& seed) {
  return R"({"id": "h0.090_t000", "index": )" + index + R"(, "trial": 0, "seed": )" + seed +
         R"(, "cell": [["world.step_obstacle.height", 0.09]], "outcome": "climbed"})";
}

std::string error_of(const std::string& text) {
  try {
    record_from_json(text, "t.json", false);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Records, AcceptsTheLargestSeedExactly) {
  const TrialRecord r = record_from_json(record("3", "18446744073709551615"), "t.json", false);
  EXPECT_EQ(r.seed, 18446744073709551615ull);
  EXPECT_EQ(r.index, 3);
}

struct Tampered {
  const char* index;
  const char* seed;
  const char* expect;
};

class TamperedRecord : public ::testing::TestWithParam<Tampered> {};

TEST_P(TamperedRecord, IsRefusedNamingTheKey) {
  const Tampered& t = GetParam();
  const std::string e = error_of(record(t.index, t.seed));
  EXPECT_NE(e.find("t.json: error: bad trial record: "), std::string::npos) << e;
  EXPECT_NE(e.find(t.expect), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Numbers, TamperedRecord,
    ::testing::Values(Tampered{"1e30", "1", "'index' must be a whole number in range"},
                      Tampered{"2147483648", "1", "'index' must be a whole number in range"},
                      Tampered{"-1", "1", "'index' and 'trial' must be >= 0"},
                      Tampered{"2.5", "1", "'index' must be a whole number"},
                      Tampered{"1", "-1", "'seed' must be a whole number in range, got -1"},
                      Tampered{"1", "1e23", "'seed' must be a whole number in range"},
                      Tampered{"1", "18446744073709551616", "'seed' must be a whole number"},
                      Tampered{"1", "\"7\"", "'seed' must be a whole number"}));

}  // namespace
}  // namespace amosclimb
