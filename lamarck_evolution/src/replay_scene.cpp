#include "lamarck_evolution/replay_scene.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_core/urdf_builder.hpp"

namespace lamarck_evolution {

namespace {

std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string fitnessText(double fitness) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(6) << fitness;
  return out.str();
}

}  // namespace

void ReplayScene::DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

ReplayScene::ReplayScene(const lamarck_msgs::Individual& individual,
                         const std::optional<lamarck_msgs::Motion>& recorded, const lamarck::Config& config,
                         bool inherited)
    : simulator_(lamarck_conversions::bodyFromMsg(individual.body, config.robot.max_modules), config),
      recorded_fitness_(inherited ? individual.fitness_before : individual.fitness_after),
      motion_(chooseMotion(individual, recorded, config, inherited)),
      task_(config.task),
      robot_(config.robot) {
  const std::string problem = motion_.problem();
  if (!problem.empty()) {
    throw std::runtime_error(problem);
  }
  if (motion_.qpos_width != simulator_.model()->nq) {
    throw std::runtime_error("the motion has " + std::to_string(motion_.qpos_width) +
                             " state values per sample, the body " + std::to_string(simulator_.model()->nq) +
                             ": it is another body's");
  }
  data_.reset(mj_makeData(simulator_.model()));
  poseAt(0.0);
}

lamarck::Motion ReplayScene::chooseMotion(const lamarck_msgs::Individual& individual,
                                          const std::optional<lamarck_msgs::Motion>& recorded,
                                          const lamarck::Config& config, bool inherited) {
  if (recorded && !inherited) {
    lamarck::Motion motion = lamarck_conversions::motionFromMsg(*recorded);
    const std::string problem = motion.problem();
    if (problem.empty()) {
      note_ = "its recorded motion (" + shortNumber(motion.rate) + " Hz), no simulation";
      return motion;
    }
    note_ = "the recorded motion is unusable (" + problem + "): ";
  } else if (!inherited) {
    note_ = individual.was_learned
                ? "the bag holds no motion of it (recorded before motions were, or with recording.motion_rate 0): "
                : "it was not learned (a body without hinges), so no motion was recorded: ";
  }
  // A run that recorded no motions still replays at the usual rate.
  const double rate =
      config.recording.motion_rate > 0.0 ? config.recording.motion_rate : lamarck::RecordingConfig().motion_rate;
  const std::vector<double>& weights = inherited ? individual.inherited.weights : individual.learned.weights;
  const lamarck::EvaluationResult result = simulator_.evaluateOne(weights, config.task, nullptr, 0.0, rate);
  note_ += "simulated again with the run's recorded configuration: fitness " + fitnessText(result.fitness) +
           " (recorded " + fitnessText(recorded_fitness_) + ")";
  return result.motion;
}

std::vector<double> ReplayScene::frameTimes(double frame_rate) const {
  const auto last = static_cast<long>(std::floor(duration() * frame_rate + 1e-9));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(last + 1));
  for (long f = 0; f <= last; ++f) {
    times.push_back(static_cast<double>(f) / frame_rate);
  }
  return times;
}

ReplayScene::~ReplayScene() = default;

void ReplayScene::poseAt(double t) {
  time_ = t;
  const std::vector<double> state = motion_.stateAt(t);
  std::copy(state.begin(), state.end(), data_->qpos);
  mj_kinematics(simulator_.model(), data_.get());
}

lamarck_conversions::SceneStream ReplayScene::stream(const lamarck_conversions::SceneFrames& frames) const {
  return lamarck_conversions::SceneStream(simulator_.model(), task_.targets, task_.target_tolerance, frames);
}

std::string ReplayScene::urdf(const std::string& link_prefix) const {
  return lamarck::buildUrdf(simulator_.model(), robot_, link_prefix);
}

}  // namespace lamarck_evolution
