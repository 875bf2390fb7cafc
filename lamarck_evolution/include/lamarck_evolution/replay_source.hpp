// What a replay needs from a run's bag: the run's configuration, the individual asked for (the
// fittest of the last generation, the K-th fittest, or an id) and its recorded motion.
#pragma once

#include <lamarck_msgs/Individual.h>
#include <lamarck_msgs/Motion.h>
#include <lamarck_msgs/RunInfo.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lamarck_core/config.hpp"

namespace lamarck_evolution {

/// Which individual to replay.
struct Selection {
  enum class By { rank, id };
  By by = By::rank;
  std::uint32_t value = 1;  ///< the rank (1: the fittest) or the id

  static Selection best() { return {By::rank, 1}; }
  static Selection rank(std::uint32_t k) { return {By::rank, k}; }
  static Selection id(std::uint32_t id) { return {By::id, id}; }
  std::string describe() const;
};

class ReplaySource {
 public:
  /// Reads the run's information, individuals and last generation; throws std::runtime_error
  /// for a bag that cannot be read or holds no run.
  explicit ReplaySource(std::string bag_path);

  const lamarck_msgs::RunInfo& info() const { return info_; }
  /// The run's configuration, as recorded (its physics are what the replay uses).
  const lamarck::Config& config() const { return config_; }

  /// Ids of the last generation's population, fittest first (ties: lower id first; an unstable
  /// evaluation, NaN, last). Before the first generation is complete: every recorded individual.
  const std::vector<std::uint32_t>& ranking() const { return ranking_; }
  /// The generation the ranking is of, or none when it is of every recorded individual.
  std::optional<std::uint32_t> rankedGeneration() const { return ranked_generation_; }

  /// The id a selection names; throws std::runtime_error with what the bag does hold.
  std::uint32_t select(const Selection& selection) const;
  const lamarck_msgs::Individual& individual(std::uint32_t id) const;
  /// The individual's recorded motion, or none (bags recorded before motions were, or
  /// recording.motion_rate 0).
  std::optional<lamarck_msgs::Motion> motion(std::uint32_t id) const;

 private:
  std::string path_;
  lamarck_msgs::RunInfo info_;
  lamarck::Config config_;
  std::map<std::uint32_t, lamarck_msgs::Individual> individuals_;
  std::vector<std::uint32_t> ranking_;
  std::optional<std::uint32_t> ranked_generation_;
};

}  // namespace lamarck_evolution
