#include "lamarck_evolution/run_record.hpp"

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <fstream>
#include <stdexcept>

namespace lamarck_evolution {

namespace {

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

ros::Time stampNow() {
  const ros::WallTime now = ros::WallTime::now();
  return ros::Time(now.sec, now.nsec);
}

}  // namespace

RunContents readRun(const std::string& path) {
  RunContents contents;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery({kRunInfoTopic, kIndividualsTopic, kGenerationsTopic}));
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == kRunInfoTopic) {
        if (auto info = m.instantiate<lamarck_msgs::RunInfo>()) {
          contents.info = *info;
        }
      } else if (m.getTopic() == kIndividualsTopic) {
        if (auto individual = m.instantiate<lamarck_msgs::Individual>()) {
          contents.individuals.emplace(individual->id, *individual);
        }
      } else if (m.getTopic() == kGenerationsTopic) {
        if (auto generation = m.instantiate<lamarck_msgs::Generation>()) {
          contents.generations.emplace(generation->index, *generation);
        }
      }
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot read the bag " + path + ": " + e.what());
  }
  return contents;
}

RunRecorder::RunRecorder(std::string path, bool append) : path_(std::move(path)), exists_(append) {
  if (!append && fileExists(path_)) {
    throw std::runtime_error("the bag " + path_ + " exists already");
  }
  if (append && !fileExists(path_)) {
    throw std::runtime_error("the bag " + path_ + " does not exist");
  }
}

template <typename Message>
void RunRecorder::append(const std::string& topic, const Message& msg) {
  // Open, write, close: the bag is indexed and complete on disk between messages.
  rosbag::Bag bag;
  bag.setCompression(rosbag::compression::LZ4);
  bag.open(path_, exists_ ? rosbag::bagmode::Append : rosbag::bagmode::Write);
  exists_ = true;
  bag.write(topic, stampNow(), msg);
  bag.close();
}

void RunRecorder::write(const std::string& topic, const lamarck_msgs::RunInfo& msg) { append(topic, msg); }
void RunRecorder::write(const std::string& topic, const lamarck_msgs::Individual& msg) { append(topic, msg); }
void RunRecorder::write(const std::string& topic, const lamarck_msgs::Generation& msg) { append(topic, msg); }
void RunRecorder::write(const std::string& topic, const lamarck_msgs::RecordedMotion& msg) { append(topic, msg); }

}  // namespace lamarck_evolution
