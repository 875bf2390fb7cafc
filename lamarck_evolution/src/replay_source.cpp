#include "lamarck_evolution/replay_source.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "lamarck_evolution/run_record.hpp"

namespace lamarck_evolution {

std::string Selection::describe() const {
  if (by == By::id) {
    return "individual " + std::to_string(value);
  }
  return value == 1 ? "the fittest individual" : "the individual of rank " + std::to_string(value);
}

ReplaySource::ReplaySource(std::string bag_path) : path_(std::move(bag_path)) {
  const RunContents run = readRun(path_);
  if (!run.info) {
    throw std::runtime_error(path_ + " holds no run information (topic " + std::string(kRunInfoTopic) + ")");
  }
  info_ = *run.info;
  try {
    config_ = lamarck::parseRecordedConfig(info_.config_yaml);
  } catch (const std::exception& e) {
    throw std::runtime_error(path_ + ": the recorded configuration: " + e.what());
  }
  individuals_ = run.individuals;
  if (!run.generations.empty()) {
    const lamarck_msgs::Generation& last = run.generations.rbegin()->second;
    ranked_generation_ = last.index;
    ranking_ = last.population;
  } else {
    for (const auto& entry : individuals_) {
      ranking_.push_back(entry.first);
    }
  }
  // Ids of the population whose individual the bag lacks cannot be replayed: leave them out.
  ranking_.erase(std::remove_if(ranking_.begin(), ranking_.end(),
                                [this](std::uint32_t id) { return individuals_.count(id) == 0; }),
                 ranking_.end());
  const auto fitness = [this](std::uint32_t id) {
    const double f = individuals_.at(id).fitness_after;
    return std::isnan(f) ? -std::numeric_limits<double>::infinity() : f;
  };
  std::stable_sort(ranking_.begin(), ranking_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return fitness(a) != fitness(b) ? fitness(a) > fitness(b) : a < b;
  });
}

std::uint32_t ReplaySource::select(const Selection& selection) const {
  if (selection.by == Selection::By::id) {
    if (individuals_.count(selection.value) == 0) {
      const std::string held = individuals_.empty() ? "none"
                                                    : std::to_string(individuals_.begin()->first) + " to " +
                                                          std::to_string(individuals_.rbegin()->first);
      throw std::runtime_error(path_ + " holds no individual " + std::to_string(selection.value) +
                               " (ids held: " + held + ")");
    }
    return selection.value;
  }
  if (selection.value < 1 || selection.value > ranking_.size()) {
    throw std::runtime_error("rank " + std::to_string(selection.value) + " asked for, but " + path_ + " ranks " +
                             std::to_string(ranking_.size()) + " individuals");
  }
  return ranking_[selection.value - 1];
}

const lamarck_msgs::Individual& ReplaySource::individual(std::uint32_t id) const {
  const auto found = individuals_.find(id);
  if (found == individuals_.end()) {
    throw std::runtime_error(path_ + " holds no individual " + std::to_string(id));
  }
  return found->second;
}

std::optional<lamarck_msgs::Motion> ReplaySource::motion(std::uint32_t id) const {
  try {
    rosbag::Bag bag(path_, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(kMotionsTopic));
    for (const rosbag::MessageInstance& m : view) {
      if (auto recorded = m.instantiate<lamarck_msgs::RecordedMotion>()) {
        if (recorded->id == id) {
          return recorded->motion;
        }
      }
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot read the bag " + path_ + ": " + e.what());
  }
  return std::nullopt;
}

}  // namespace lamarck_evolution
