// The fuzz targets of test/fuzz (docs/fuzzing.md) over their committed corpus and the inputs of
// past findings, built without libFuzzer: each input must be accepted or rejected with the
// documented exception, never crash. Also the length check the message targets apply first.
#include <gtest/gtest.h>
#include <lamarck_msgs/RobotBody.h>
#include <ros/serialization.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "messages.hpp"
#include "text_files.hpp"

namespace {

namespace fs = std::filesystem;

using Target = int (*)(const std::uint8_t*, std::size_t);

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs a target over every file of corpus/<name> and regressions/<name>; returns how many.
int runAll(const std::string& name, Target target) {
  int count = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(LAMARCK_FUZZ_DIR) / kind / name;
    if (!fs::is_directory(dir)) {
      continue;
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) {
        continue;
      }
      SCOPED_TRACE(entry.path().string());
      const std::vector<std::uint8_t> bytes = readBytes(entry.path());
      EXPECT_EQ(target(bytes.data(), bytes.size()), 0);
      ++count;
    }
  }
  return count;
}

std::vector<std::uint8_t> serialized(const lamarck_msgs::RobotBody& msg) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(msg));
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, msg);
  return bytes;
}

TEST(FuzzCorpus, RobotBodyMessage) { EXPECT_GT(runAll("robot_body_message", lamarck_fuzz::fuzzRobotBodyMessage), 0); }

TEST(FuzzCorpus, EvaluateRequest) { EXPECT_GT(runAll("evaluate_request", lamarck_fuzz::fuzzEvaluateRequest), 0); }

TEST(FuzzCorpus, RobotFile) { EXPECT_GT(runAll("robot_file", lamarck_fuzz::fuzzRobotFile), 0); }

TEST(FuzzCorpus, Config) { EXPECT_GT(runAll("config", lamarck_fuzz::fuzzConfig), 0); }

TEST(FuzzLengths, DeclaredModulesMustFitTheBytes) {
  lamarck_msgs::RobotBody msg;
  msg.modules.resize(3);
  std::vector<std::uint8_t> bytes = serialized(msg);
  EXPECT_TRUE(lamarck_fuzz::robotBodyLengthsFit(bytes.data(), bytes.size()));
  // One module more than the bytes hold.
  bytes[0] = 4;
  EXPECT_FALSE(lamarck_fuzz::robotBodyLengthsFit(bytes.data(), bytes.size()));
  // 2^32 - 1 modules in four bytes.
  const std::vector<std::uint8_t> huge{0xff, 0xff, 0xff, 0xff};
  EXPECT_FALSE(lamarck_fuzz::robotBodyLengthsFit(huge.data(), huge.size()));
  EXPECT_EQ(lamarck_fuzz::fuzzRobotBodyMessage(huge.data(), huge.size()), 0);
  // A truncated length is left to roscpp, which throws for it.
  EXPECT_TRUE(lamarck_fuzz::robotBodyLengthsFit(huge.data(), 2));
}

TEST(FuzzLengths, DeclaredBrainsMustFitTheBytes) {
  // Empty settings and digest, an empty body, then 2^32 - 1 weight vectors.
  const std::vector<std::uint8_t> bytes{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xff};
  EXPECT_FALSE(lamarck_fuzz::evaluateRequestLengthsFit(bytes.data(), bytes.size()));
  EXPECT_TRUE(lamarck_fuzz::evaluateRequestLengthsFit(bytes.data(), 12));
}

TEST(FuzzLengths, DeclaredSettingsMustFitTheBytes) {
  // A settings string of 2^32 - 1 bytes in four bytes.
  const std::vector<std::uint8_t> bytes{0xff, 0xff, 0xff, 0xff};
  EXPECT_FALSE(lamarck_fuzz::evaluateRequestLengthsFit(bytes.data(), bytes.size()));
  EXPECT_EQ(lamarck_fuzz::fuzzEvaluateRequest(bytes.data(), bytes.size()), 0);
}

}  // namespace
