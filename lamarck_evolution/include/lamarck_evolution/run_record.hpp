// A run's rosbag: the run's configuration, every individual and every generation.
//
// Topics: /lamarck/run_info (RunInfo, once, first), /lamarck/individuals (Individual, one per
// individual ever made, in the order learning finished), /lamarck/generations (Generation,
// one per completed generation), /lamarck/motions (RecordedMotion: the whole state of each
// individual's evaluated brain at recording.motion_rate, written just before the individual). The bag is closed after
// every message, so that it is always complete and indexed on disk: an evolver killed at any time leaves a readable bag
// to resume.
#pragma once

#include <lamarck_msgs/Generation.h>
#include <lamarck_msgs/Individual.h>
#include <lamarck_msgs/RecordedMotion.h>
#include <lamarck_msgs/RunInfo.h>

#include <map>
#include <optional>
#include <string>

#include "lamarck_core/evolution.hpp"

namespace lamarck_evolution {

constexpr const char* kRunInfoTopic = "/lamarck/run_info";
constexpr const char* kIndividualsTopic = "/lamarck/individuals";
constexpr const char* kGenerationsTopic = "/lamarck/generations";
constexpr const char* kMotionsTopic = "/lamarck/motions";

/// What an existing bag holds (for resuming).
struct RunContents {
  std::optional<lamarck_msgs::RunInfo> info;
  std::map<std::uint32_t, lamarck_msgs::Individual> individuals;
  std::map<std::uint32_t, lamarck_msgs::Generation> generations;
};

/// Reads a run's bag; throws std::runtime_error when it cannot be read.
RunContents readRun(const std::string& path);

class RunRecorder {
 public:
  /// Creates a new bag (fails if the file exists) or, with append, continues an existing one.
  RunRecorder(std::string path, bool append);

  void write(const std::string& topic, const lamarck_msgs::RunInfo& msg);
  void write(const std::string& topic, const lamarck_msgs::Individual& msg);
  void write(const std::string& topic, const lamarck_msgs::Generation& msg);
  void write(const std::string& topic, const lamarck_msgs::RecordedMotion& msg);
  const std::string& path() const { return path_; }

 private:
  template <typename Message>
  void append(const std::string& topic, const Message& msg);

  std::string path_;
  bool exists_;
};

}  // namespace lamarck_evolution
