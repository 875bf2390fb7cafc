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
#include "lamarck_core/config.hpp"
#include "lamarck_core/motion.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck_evolution {

/// An individual of a run's bag made ready to play: the body's compiled model (with the run's
/// physics) and the motion it plays, the one the bag recorded or, where the bag holds none or for
/// the brain as born, one simulation of the brain on that same model.
class ReplayScene {
 public:
  /// Throws std::invalid_argument for a body that does not decode and std::runtime_error when
  /// neither a usable motion nor a simulation is to be had.
  ReplayScene(const lamarck_msgs::Individual& individual, const std::optional<lamarck_msgs::Motion>& recorded,
              const lamarck::Config& config, bool inherited);
  ~ReplayScene();
  ReplayScene(const ReplayScene&) = delete;
  ReplayScene& operator=(const ReplayScene&) = delete;

  /// The played brain's recorded fitness (after learning, or before it for the brain as born).
  double recordedFitness() const { return recorded_fitness_; }
  /// For the user: where the motion came from.
  const std::string& note() const { return note_; }

  double duration() const { return motion_.duration(); }
  /// The simulated times of a replay at `frame_rate` frames per second: 0, 1 / rate, ... up to
  /// the end of the motion.
  std::vector<double> frameTimes(double frame_rate) const;
  /// Poses the robot as it was at simulated time t (clamped to the motion's span).
  void poseAt(double t);
  /// The state of the current pose (its kinematics current).
  const mjData_* data() const { return data_.get(); }
  /// The messages of successive frames of this body's walks among the task's targets.
  lamarck_conversions::SceneStream stream(const lamarck_conversions::SceneFrames& frames) const;
  /// The body's URDF, every link named with `link_prefix` first.
  std::string urdf(const std::string& link_prefix) const;

 private:
  /// The recorded motion when usable, else a simulation's; sets note_.
  lamarck::Motion chooseMotion(const lamarck_msgs::Individual& individual,
                               const std::optional<lamarck_msgs::Motion>& recorded, const lamarck::Config& config,
                               bool inherited);

  lamarck::Simulator simulator_;  // owns the compiled model
  double recorded_fitness_ = 0.0;
  std::string note_;
  lamarck::Motion motion_;
  lamarck::TaskConfig task_;
  lamarck::RobotConfig robot_;
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  std::unique_ptr<mjData_, DataDeleter> data_;
  double time_ = 0.0;
};

}  // namespace lamarck_evolution
