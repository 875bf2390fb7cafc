#include "lamarck_core/simulator.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "lamarck_core/environment.hpp"
#include "lamarck_core/locomotion.hpp"
#include "lamarck_core/point_navigation.hpp"
#include "lamarck_core/worker_pool.hpp"

namespace lamarck {

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Warnings that mean the physics can no longer be trusted.
constexpr std::array<int, 6> kFatalWarnings{mjWARN_BADQACC, mjWARN_BADQPOS,     mjWARN_BADQVEL,
                                            mjWARN_BADCTRL, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL};

std::string fatalWarning(const mjData* d) {
  for (int w : kFatalWarnings) {
    if (d->warning[w].number > 0) {
      std::ostringstream out;
      out << "MuJoCo warning " << w << " at t = " << d->time << " s (";
      switch (w) {
        case mjWARN_BADQACC:
          out << "bad qacc: the simulation diverged";
          break;
        case mjWARN_BADQPOS:
          out << "bad qpos";
          break;
        case mjWARN_BADQVEL:
          out << "bad qvel";
          break;
        case mjWARN_BADCTRL:
          out << "bad ctrl";
          break;
        default:
          out << "contact or constraint buffer full";
      }
      out << ")";
      return out.str();
    }
  }
  return {};
}

/// MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in the working
/// directory. The simulator reads the warning counters of mjData instead and reports
/// instability in the result, so the text warnings are dropped.
void quietWarning(const char* /*message*/) {}

}  // namespace

double simulationTime(const mjData* data) { return data->time; }

Vec2 corePosition(const mjData* data) { return Vec2{data->qpos[0], data->qpos[1]}; }

int stepsPer(double period, double timestep, const char* what) {
  const double ratio = period / timestep;
  const double rounded = std::round(ratio);
  if (rounded < 1.0 || std::fabs(ratio - rounded) > 1e-6 * std::max(1.0, ratio)) {
    std::ostringstream out;
    out << what << " period " << period << " s is not a whole number of physics timesteps (" << timestep << " s)";
    throw std::invalid_argument(out.str());
  }
  return static_cast<int>(rounded);
}

Simulator::Simulator(const Body& body, const Config& config)
    : body_(body),
      config_(config),
      layout_(CpgLayout::fromBody(body, config.cpg)),
      mjcf_(buildMjcf(body, config.robot, config.physics, config.environment)),
      model_(compileMjcf(mjcf_, config.environment)) {
  mju_user_warning = quietWarning;
  for (int h : body_.hinges()) {
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, ("hinge_" + std::to_string(h)).c_str());
    hinge_joint_.push_back(joint);
    hinge_qpos_.push_back(model_->jnt_qposadr[joint]);
  }
  start_height_ = startHeight(model_.get(), config.environment);
}

double dropHeight(const mjModel* model) {
  // The robot's boxes in the model's initial pose: the lowest corner of any of them.
  DataPtr data(mj_makeData(model));
  mj_kinematics(model, data.get());
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == 0 || model->geom_type[g] != mjGEOM_BOX) {
      continue;
    }
    const mjtNum* axes = data->geom_xmat + 9 * static_cast<std::ptrdiff_t>(g);
    const mjtNum* half = model->geom_size + 3 * static_cast<std::ptrdiff_t>(g);
    const double reach = std::fabs(axes[6]) * half[0] + std::fabs(axes[7]) * half[1] + std::fabs(axes[8]) * half[2];
    lowest = std::min(lowest, data->geom_xpos[3 * g + 2] - reach);
  }
  return std::isfinite(lowest) ? -lowest : 0.0;
}

double startHeight(const mjModel* model, const EnvironmentConfig& environment) {
  const double drop = dropHeight(model);
  if (environment.kind == EnvironmentKind::kFlat) {
    return drop;
  }
  // The robot's footprint in its initial pose (the core over the origin), and the highest ground
  // under it: the lowest corner clears that.
  DataPtr data(mj_makeData(model));
  mj_kinematics(model, data.get());
  std::array<double, 4> box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == 0 || model->geom_type[g] != mjGEOM_BOX) {
      continue;
    }
    const mjtNum* axes = data->geom_xmat + 9 * static_cast<std::ptrdiff_t>(g);
    const mjtNum* half = model->geom_size + 3 * static_cast<std::ptrdiff_t>(g);
    const double reach_x = std::fabs(axes[0]) * half[0] + std::fabs(axes[1]) * half[1] + std::fabs(axes[2]) * half[2];
    const double reach_y = std::fabs(axes[3]) * half[0] + std::fabs(axes[4]) * half[1] + std::fabs(axes[5]) * half[2];
    const mjtNum* centre = data->geom_xpos + 3 * static_cast<std::ptrdiff_t>(g);
    box[0] = std::min(box[0], centre[0] - reach_x);
    box[1] = std::max(box[1], centre[0] + reach_x);
    box[2] = std::min(box[2], centre[1] - reach_y);
    box[3] = std::max(box[3], centre[1] + reach_y);
  }
  if (!std::isfinite(box[0])) {
    return drop;
  }
  const HeightField field = environment.kind == EnvironmentKind::kRough ? roughTerrain(environment) : HeightField{};
  return drop + highestGround(environment, &field, box[0], box[1], box[2], box[3]);
}

Simulator::~Simulator() = default;

std::string Simulator::checkBatch(const std::vector<std::vector<double>>& batch, const TaskConfig& task,
                                  double motion_rate) const {
  if (batch.empty()) {
    return "the batch holds no weight vectors";
  }
  try {
    validateTask(task);
    const double dt = config_.physics.timestep;
    stepsPer(1.0 / task.control_rate, dt, "control");
    stepsPer(1.0 / task.sample_rate, dt, "sample");
    if (!std::isfinite(motion_rate) || motion_rate < 0.0) {
      throw std::invalid_argument("the motion rate must be 0 (none) or positive");
    }
    if (motion_rate > 0.0) {
      stepsPer(1.0 / motion_rate, dt, "motion");
    }
  } catch (const std::exception& e) {
    return std::string("task: ") + e.what();
  }
  for (std::size_t k = 0; k < batch.size(); ++k) {
    const std::string problem = checkWeights(layout_, batch[k]);
    if (!problem.empty()) {
      return "vector " + std::to_string(k) + ": " + problem;
    }
  }
  return {};
}

std::vector<EvaluationResult> Simulator::evaluate(const std::vector<std::vector<double>>& batch, const TaskConfig& task,
                                                  int threads, double motion_rate) const {
  const std::string problem = checkBatch(batch, task, motion_rate);
  if (!problem.empty()) {
    throw std::invalid_argument(problem);
  }
  std::vector<EvaluationResult> results(batch.size());
  // One mjData per worker, made by the worker for its first vector; run() resets it for each.
  std::vector<DataPtr> data(static_cast<std::size_t>(workerCount(batch.size(), threads)));
  parallelFor(batch.size(), threads, [&](std::size_t k, int worker) {
    DataPtr& d = data[static_cast<std::size_t>(worker)];
    if (!d) {
      d.reset(mj_makeData(model_.get()));
    }
    results[k] = run(d.get(), batch[k], task, nullptr, 0.0, motion_rate);
  });
  return results;
}

EvaluationResult Simulator::evaluateOne(const std::vector<double>& weights, const TaskConfig& task,
                                        const FrameCallback& on_frame, double frame_period, double motion_rate) const {
  const std::string problem = checkBatch({weights}, task, motion_rate);
  if (!problem.empty()) {
    throw std::invalid_argument(problem);
  }
  DataPtr data(mj_makeData(model_.get()));
  return run(data.get(), weights, task, on_frame, frame_period, motion_rate);
}

EvaluationResult Simulator::run(mjData* d, const std::vector<double>& weights, const TaskConfig& task,
                                const FrameCallback& on_frame, double frame_period, double motion_rate) const {
  using Clock = std::chrono::steady_clock;
  Clock::duration stepping{0};
  const mjModel* m = model_.get();
  const double dt = config_.physics.timestep;
  const int control_steps = stepsPer(1.0 / task.control_rate, dt, "control");
  const int sample_steps = stepsPer(1.0 / task.sample_rate, dt, "sample");
  const int frame_steps = on_frame ? std::max(1, static_cast<int>(std::lround(frame_period / dt))) : 0;
  const int motion_steps = motion_rate > 0.0 ? stepsPer(1.0 / motion_rate, dt, "motion") : 0;
  const auto total_steps = static_cast<long>(std::lround(task.duration / dt));
  const double control_period = 1.0 / task.control_rate;

  mj_resetData(m, d);
  d->qpos[2] = start_height_;
  mj_kinematics(m, d);

  CpgNetwork cpg(layout_, weights, config_.cpg.initial_state);
  Steering steering(task);
  const std::size_t hinges = hinge_qpos_.size();
  // The original code's timing ("delayed"): the first control step comes one control period
  // into the simulation, and each steers by the core position sampled one period before.
  const bool delayed = task.control_timing == ControlTiming::kDelayed;
  // Side of each hinge, fixed at the first control step as the original code did: +1 "left"
  // (world anchor x > 0, i.e. ahead of the core), -1 "right" (x < 0), 0 neither (never steered).
  std::vector<int> side(hinges, 0);
  bool sides_known = false;
  const auto fixSides = [&]() {
    for (std::size_t i = 0; i < hinges; ++i) {
      const double x = d->xanchor[3 * static_cast<std::ptrdiff_t>(hinge_joint_[i])];
      side[i] = x > 0.0 ? 1 : (x < 0.0 ? -1 : 0);
    }
    sides_known = true;
  };

  EvaluationResult result;
  bool state_finite = true;  // every sampled state
  const auto sample = [&]() {
    result.times.push_back(d->time);
    result.core_positions.push_back({d->qpos[0], d->qpos[1], d->qpos[2]});
    state_finite = state_finite && std::all_of(d->qpos, d->qpos + m->nq, [](double v) { return std::isfinite(v); });
  };
  const auto samples_expected = static_cast<std::size_t>(total_steps / sample_steps + 1);
  result.times.reserve(samples_expected);
  result.core_positions.reserve(samples_expected);
  Motion& motion = result.motion;
  const auto recordMotion = [&]() {
    motion.times.push_back(d->time);
    motion.qpos.insert(motion.qpos.end(), d->qpos, d->qpos + m->nq);
  };
  if (motion_steps > 0) {
    motion.rate = motion_rate;
    motion.qpos_width = m->nq;
    const auto motion_samples = static_cast<std::size_t>(total_steps / motion_steps + 1);
    motion.times.reserve(motion_samples);
    motion.qpos.reserve(motion_samples * static_cast<std::size_t>(m->nq));
    recordMotion();
  }
  sample();
  if (on_frame) {
    on_frame(m, d);
  }
  const double limit = config_.cpg.output_limit;
  const CpgOutput output = config_.cpg.output;
  const auto jointTarget = [limit, output](double x) {
    switch (output) {
      case CpgOutput::kTanh:
        return limit * std::tanh(x / limit);
      case CpgOutput::kClip:
        return std::clamp(x, -limit, limit);
    }
    throw std::logic_error("jointTarget: an unknown cpg.output");
  };
  // The core position the steering sees: the current one, or (delayed) the last sample taken
  // before this instant; the original code sampled after controlling in the same step.
  const auto steeringPosition = [&]() {
    std::size_t k = result.core_positions.size() - 1;
    if (delayed && k > 0 && result.times[k] >= d->time - 0.5 * dt) {
      --k;
    }
    return delayed ? Vec2{result.core_positions[k][0], result.core_positions[k][1]} : Vec2{d->qpos[0], d->qpos[1]};
  };
  for (long step = 0; step < total_steps; ++step) {
    if (step % control_steps == 0 && !(delayed && step == 0)) {
      result.problem = fatalWarning(d);
      if (!result.problem.empty()) {
        break;
      }
      if (!sides_known) {
        fixSides();
      }
      cpg.step(control_period);
      double left = 1.0;
      double right = 1.0;
      steering.update(steeringPosition(), left, right);
      for (std::size_t i = 0; i < hinges; ++i) {
        const double x = cpg.x(static_cast<int>(i));
        // eq. 2 of the paper (tanh), or the original code's clip.
        double target = jointTarget(x);
        target *= side[i] > 0 ? left : (side[i] < 0 ? right : 1.0);
        d->ctrl[2 * i] = target;
        d->ctrl[2 * i + 1] = 0.0;
      }
    }
    const Clock::time_point before_step = Clock::now();
    mj_step(m, d);
    stepping += Clock::now() - before_step;
    if ((step + 1) % sample_steps == 0) {
      sample();
    }
    if (motion_steps > 0 && (step + 1) % motion_steps == 0) {
      recordMotion();
    }
    if (frame_steps > 0 && (step + 1) % frame_steps == 0) {
      on_frame(m, d);
    }
  }
  result.stepping_seconds = std::chrono::duration<double>(stepping).count();
  if (result.problem.empty()) {
    result.problem = fatalWarning(d);
  }
  if (!state_finite && result.problem.empty()) {
    result.problem = "the state became non-finite (NaN or infinity)";
  }
  result.final_position = result.core_positions.back();
  if (!result.problem.empty()) {
    result.stable = false;
    result.fitness = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  std::vector<Vec2> path;
  path.reserve(result.core_positions.size());
  for (const auto& p : result.core_positions) {
    path.push_back(Vec2{p[0], p[1]});
  }
  const FitnessResult fitness = taskFitness(path, task);
  result.fitness = fitness.fitness;
  result.targets_reached = fitness.targets_reached;
  return result;
}

}  // namespace lamarck
