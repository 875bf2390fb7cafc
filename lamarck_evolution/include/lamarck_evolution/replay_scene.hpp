// An individual's motion played back on its body: forward kinematics of the body's compiled
// model (with the run's physics) at any simulated time, and the scene rviz shows of it.
#pragma once

#include <lamarck_msgs/Individual.h>
#include <lamarck_msgs/Motion.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lamarck_conversions/scene_messages.hpp"
#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/motion.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck_evolution {

/// What a replay plays and where it came from.
struct ReplayPlan {
  lamarck::Motion motion;
  bool simulated = false;          ///< true: simulated again here (the bag holds no motion for it)
  double fitness = 0.0;            ///< the played brain's recorded fitness
  double simulated_fitness = 0.0;  ///< of the new simulation, when simulated
  std::string note;                ///< for the user: where the motion came from
};

/// The motion to play for an individual: the recorded one when given, else (or for the
/// inherited brain) one simulation of the brain with the run's configuration, recording its
/// motion at `rate`. Throws std::runtime_error when neither works.
ReplayPlan planReplay(const lamarck_msgs::Individual& individual, const std::optional<lamarck_msgs::Motion>& recorded,
                      const lamarck::Config& config, bool inherited, double rate);

class ReplayScene {
 public:
  /// Compiles the body's model; throws for a motion that does not fit it.
  ReplayScene(const lamarck::Body& body, const lamarck::Config& config, lamarck::Motion motion);
  ~ReplayScene();
  ReplayScene(const ReplayScene&) = delete;
  ReplayScene& operator=(const ReplayScene&) = delete;

  double duration() const { return motion_.duration(); }
  /// Poses the robot as it was at simulated time t (clamped to the motion's span).
  void poseAt(double t);
  /// The scene of the current pose: frames, boxes, the path up to the current time, targets.
  lamarck_conversions::SceneMessages messages(const ros::Time& stamp,
                                              const lamarck_conversions::SceneFrames& frames) const;
  /// The core's position of the current pose.
  lamarck::Vec2 core() const;

 private:
  lamarck::Simulator simulator_;  // owns the compiled model
  lamarck::Motion motion_;
  lamarck::TaskConfig task_;
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  std::unique_ptr<mjData_, DataDeleter> data_;
  double time_ = 0.0;
};

}  // namespace lamarck_evolution
