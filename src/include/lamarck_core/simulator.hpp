// Evaluates CPG weight vectors on one body in MuJoCo, a whole batch in parallel.
//
// The body's MJCF is compiled once into one mjModel that every worker thread shares; each
// worker steps its own mjData. An evaluation starts from a fresh mjData, so the result of a
// weight vector never depends on the number of threads or on the other vectors of the batch.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/motion.hpp"

struct mjData_;

namespace lamarck {

struct EvaluationResult {
  double fitness = 0.0;  ///< NaN when the simulation went unstable
  int targets_reached = 0;
  std::array<double, 3> final_position{0.0, 0.0, 0.0};
  bool stable = true;
  std::string problem;  ///< what went wrong when not stable
  // The path at the sample rate: time and core position (the whole state is the motion's).
  std::vector<double> times;
  std::vector<std::array<double, 3>> core_positions;
  /// The whole state at the motion rate asked for (for replay without simulation); empty when
  /// none was asked for.
  Motion motion;
  /// Wall time spent inside mj_step: the benchmark sets it against the evaluation's wall time
  /// to show what the controller, steering, sampling and bookkeeping add to the physics.
  double stepping_seconds = 0.0;
};

/// Called during an evaluation with the model and the current state (for live viewing).
using FrameCallback = std::function<void(const mjModel_*, const mjData_*)>;

class Simulator {
 public:
  /// Builds and compiles the body's model. Throws std::invalid_argument for a body whose
  /// CPG cannot be laid out and std::runtime_error when MuJoCo rejects the model.
  Simulator(const Body& body, const Config& config);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Body& body() const { return body_; }
  const CpgLayout& layout() const { return layout_; }
  const std::string& mjcf() const { return mjcf_; }
  const mjModel_* model() const { return model_.get(); }

  /// Checks a batch before any simulation: returns an empty string or the first problem.
  /// `motion_rate` (Hz, 0: none) must be a whole number of timesteps per sample.
  std::string checkBatch(const std::vector<std::vector<double>>& batch, const TaskConfig& task,
                         double motion_rate = 0.0) const;

  /// Evaluates every vector of the batch with up to `threads` workers (0: the machine's
  /// cores), recording each one's motion at `motion_rate` when it is positive. Throws
  /// std::invalid_argument when checkBatch finds a problem. Recording changes no result.
  std::vector<EvaluationResult> evaluate(const std::vector<std::vector<double>>& batch, const TaskConfig& task,
                                         int threads, double motion_rate = 0.0) const;

  /// Evaluates one vector in the calling thread, calling `on_frame` every `frame_period`
  /// simulated seconds (and at the start) when given.
  EvaluationResult evaluateOne(const std::vector<double>& weights, const TaskConfig& task,
                               const FrameCallback& on_frame = nullptr, double frame_period = 0.0,
                               double motion_rate = 0.0) const;

 private:
  EvaluationResult run(mjData_* data, const std::vector<double>& weights, const TaskConfig& task,
                       const FrameCallback& on_frame, double frame_period, double motion_rate) const;

  Body body_;
  Config config_;
  CpgLayout layout_;
  std::string mjcf_;
  ModelPtr model_;
  double start_height_ = 0.0;    // free-joint z that puts the lowest point on (or above) the ground
  std::vector<int> hinge_qpos_;  // qpos address of each hinge joint
  std::vector<int> hinge_joint_;
};

/// Simulated time and the core's ground position of a state (for frame callbacks).
double simulationTime(const mjData_* data);
Vec2 corePosition(const mjData_* data);

/// The free joint's height that puts the lowest corner of the robot's boxes, in the model's
/// initial pose, on the ground (z = 0): where every evaluation drops the robot from.
double dropHeight(const mjModel_* model);
/// The free joint's height every evaluation in `environment` starts from: dropHeight on flat
/// ground; elsewhere raised by the highest ground under the robot's footprint (the core over the
/// origin), so that the robot starts above the terrain and drops onto it.
double startHeight(const mjModel_* model, const EnvironmentConfig& environment);

/// Number of physics steps in `period` seconds; throws std::invalid_argument unless the period
/// is a whole number of timesteps.
int stepsPer(double period, double timestep, const char* what);

}  // namespace lamarck
