#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <thread>

#include "lamarck_core/evaluation_queue.hpp"
#include "lamarck_core/random.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_core/simulator_cache.hpp"

using lamarck::Body;
using lamarck::Config;
using lamarck::Simulator;

namespace {

const char* const kExamples[] = {"plus", "snake", "spider", "tee"};

Config paperConfig() { return lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml"); }

lamarck::RobotFile example(const std::string& name) {
  return lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/" + name + ".yaml");
}

std::vector<std::vector<double>> randomBatch(const Simulator& sim, int count, std::uint64_t seed) {
  lamarck::Rng rng(seed);
  std::vector<std::vector<double>> batch;
  for (int k = 0; k < count; ++k) {
    std::vector<double> w;
    for (int i = 0; i < sim.layout().parameterCount(); ++i) {
      w.push_back(rng.normal(0.0, 1.5));
    }
    batch.push_back(w);
  }
  return batch;
}

}  // namespace

TEST(Simulator, ExamplesCompileWithActuatorsPerHinge) {
  const Config config = paperConfig();
  for (const char* name : kExamples) {
    const lamarck::RobotFile robot = example(name);
    const Body body = Body::fromSpecs(robot.modules, config.robot.max_modules);
    const Simulator sim(body, config);
    EXPECT_EQ(sim.model()->nu, 2 * static_cast<int>(body.hinges().size())) << name;
    EXPECT_EQ(sim.model()->nq, 7 + static_cast<int>(body.hinges().size())) << name;
    EXPECT_EQ(sim.model()->nsite, static_cast<int>(body.size())) << name;
    EXPECT_EQ(static_cast<int>(robot.brain.size()), sim.layout().parameterCount()) << name << " brain length";
  }
}

TEST(Simulator, RobotStartsOnTheGround) {
  Config config = paperConfig();
  config.task.duration = 0.2;
  const lamarck::RobotFile robot = example("spider");
  const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
  double lowest = INFINITY;
  const auto on_frame = [&lowest](const mjModel* m, const mjData* d) {
    if (d->time > 0.0) {
      return;
    }
    for (int g = 1; g < m->ngeom; ++g) {
      const mjtNum* r = d->geom_xmat + 9 * g;
      const mjtNum* s = m->geom_size + 3 * g;
      lowest = std::min(
          lowest, d->geom_xpos[3 * g + 2] - (std::fabs(r[6]) * s[0] + std::fabs(r[7]) * s[1] + std::fabs(r[8]) * s[2]));
    }
  };
  sim.evaluateOne(robot.brain, config.task, on_frame, 0.1);
  EXPECT_NEAR(lowest, 0.0, 1e-9);
}

TEST(Simulator, PlusRobotMoves) {
  const Config config = paperConfig();
  const lamarck::RobotFile robot = example("plus");
  const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
  const auto result = sim.evaluate({robot.brain}, config.task, 1).front();
  ASSERT_TRUE(result.stable) << result.problem;
  EXPECT_GE(std::hypot(result.final_position[0], result.final_position[1]), 0.3);
  EXPECT_EQ(result.times.size(), 201U);  // 40 s at 5 Hz, both ends included
  EXPECT_EQ(result.core_positions.size(), result.times.size());
}

// Every shipped example comes with a brain that moves it at the paper's physics.
TEST(Simulator, EveryExampleMoves) {
  const Config config = paperConfig();
  for (const char* name : {"snake", "spider", "tee"}) {
    const lamarck::RobotFile robot = example(name);
    const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
    const auto result = sim.evaluate({robot.brain}, config.task, 1).front();
    ASSERT_TRUE(result.stable) << name << ": " << result.problem;
    EXPECT_GE(std::hypot(result.final_position[0], result.final_position[1]), 0.3) << name;
  }
}

TEST(Simulator, DeterministicAcrossThreadsRunsAndBatches) {
  Config config = paperConfig();
  config.task.duration = 6.0;
  const lamarck::RobotFile robot = example("spider");
  const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
  const auto batch = randomBatch(sim, 4, 11);
  // The whole state is compared through the motion, recorded at 25 Hz.
  const auto one = sim.evaluate(batch, config.task, 1, 25.0);
  const auto two = sim.evaluate(batch, config.task, 2, 25.0);
  const auto again = sim.evaluate(batch, config.task, 2, 25.0);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    EXPECT_EQ(one[k].fitness, two[k].fitness) << k;
    EXPECT_EQ(one[k].fitness, again[k].fitness) << k;
    EXPECT_EQ(one[k].motion.qpos, two[k].motion.qpos) << k;
    EXPECT_EQ(one[k].core_positions, two[k].core_positions) << k;
  }
  // A vector's result does not depend on the rest of the batch.
  const auto alone = sim.evaluate({batch[2]}, config.task, 1, 25.0);
  EXPECT_EQ(alone[0].fitness, one[2].fitness);
  EXPECT_EQ(alone[0].motion.qpos, one[2].motion.qpos);
}

TEST(Simulator, RejectsBadBatches) {
  const Config config = paperConfig();
  const lamarck::RobotFile robot = example("plus");
  const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
  EXPECT_NE(sim.checkBatch({}, config.task).find("no weight vectors"), std::string::npos);
  EXPECT_NE(sim.checkBatch({robot.brain, {1.0, 2.0}}, config.task).find("vector 1"), std::string::npos);
  std::vector<double> nan_brain = robot.brain;
  nan_brain[0] = NAN;
  EXPECT_NE(sim.checkBatch({nan_brain}, config.task).find("not finite"), std::string::npos);
  lamarck::TaskConfig bad_task = config.task;
  bad_task.control_rate = 3.0;  // 1/3 s is not a whole number of timesteps
  EXPECT_NE(sim.checkBatch({robot.brain}, bad_task).find("control period"), std::string::npos);
  EXPECT_THROW(sim.evaluate({}, config.task, 1), std::invalid_argument);
}

TEST(Simulator, ReportsUnstableSimulation) {
  Config config = paperConfig();
  config.physics.integrator = lamarck::Integrator::kEuler;
  config.physics.timestep = 0.02;
  config.physics.kp = 1e5;
  config.robot.hinge_effort = 1e5;
  config.task.duration = 4.0;
  const lamarck::RobotFile robot = example("plus");
  const Simulator sim(Body::fromSpecs(robot.modules, 10), config);
  const auto result = sim.evaluate({robot.brain}, config.task, 1).front();
  EXPECT_FALSE(result.stable);
  EXPECT_TRUE(std::isnan(result.fitness));
  EXPECT_FALSE(result.problem.empty());
}

TEST(Simulator, GroundContactsSlideAtTheLargerFrictionOfTheTwoGeoms) {
  const Config config = paperConfig();
  const lamarck::RobotFile robot = example("spider");
  const Simulator sim(Body::fromSpecs(robot.modules, config.robot.max_modules), config);
  const mjModel* m = sim.model();
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  // The ground keeps MuJoCo's default friction, the robot's geoms have their own.
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * ground], 1.0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * ground + 1], 0.005);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * ground + 2], 0.0001);
  // Let the robot settle on the ground, then read every contact.
  mjData* d = mj_makeData(m);
  d->qpos[2] = 0.05;
  for (int step = 0; step < 400; ++step) {
    mj_step(m, d);
  }
  int ground_contacts = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const int other = contact.geom1 == ground ? contact.geom2 : (contact.geom2 == ground ? contact.geom1 : -1);
    if (other < 0) {
      continue;
    }
    ++ground_contacts;
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * other], 0.7) << "robot geom " << other;
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * other + 1], 0.1) << "robot geom " << other;
    EXPECT_DOUBLE_EQ(contact.friction[0], 1.0) << "sliding friction of contact " << c;
    EXPECT_DOUBLE_EQ(contact.friction[2], 0.1) << "torsional friction of contact " << c;
  }
  mj_deleteData(d);
  EXPECT_GT(ground_contacts, 0);
}

TEST(Simulator, ActuatorForceLimitIsAKey) {
  Config config = paperConfig();
  const lamarck::RobotFile robot = example("plus");
  const Body body = Body::fromSpecs(robot.modules, config.robot.max_modules);
  {
    const Simulator sim(body, config);
    ASSERT_GT(sim.model()->nu, 0);
    for (int a = 0; a < sim.model()->nu; ++a) {
      EXPECT_EQ(sim.model()->actuator_forcelimited[a], 0) << "actuator " << a;
    }
  }
  config.physics.actuator_force_limited = true;
  const Simulator sim(body, config);
  for (int a = 0; a < sim.model()->nu; ++a) {
    EXPECT_EQ(sim.model()->actuator_forcelimited[a], 1) << "actuator " << a;
    EXPECT_DOUBLE_EQ(sim.model()->actuator_forcerange[2 * a + 1], config.robot.hinge_effort) << "actuator " << a;
  }
}

TEST(Simulator, RootBodyMassFollowsTheKey) {
  Config config = paperConfig();
  const lamarck::RobotFile robot = example("tee");
  const Body body = Body::fromSpecs(robot.modules, config.robot.max_modules);
  const auto& r = config.robot;
  double volume = r.core_size[0] * r.core_size[1] * r.core_size[2];
  double modules = r.core_mass;
  for (std::size_t m = 1; m < body.size(); ++m) {
    const lamarck::Module& module = body.module(static_cast<int>(m));
    // The tee: the core and the frames of its three hinges make the core's rigid body; the
    // brick sits on a hinge's servo.
    if (module.parent != 0) {
      continue;
    }
    if (module.type == lamarck::ModuleType::kBrick) {
      volume += r.brick_size[0] * r.brick_size[1] * r.brick_size[2];
      modules += r.brick_mass;
    } else if (module.type == lamarck::ModuleType::kHinge) {
      volume += r.hinge_frame_size[0] * r.hinge_frame_size[1] * r.hinge_frame_size[2];
      modules += r.hinge_frame_mass;
    }
  }
  ASSERT_EQ(config.robot.root_body_mass, lamarck::RootBodyMass::kDensity);
  {
    const Simulator sim(body, config);
    const int core = mj_name2id(sim.model(), mjOBJ_BODY, "core");
    EXPECT_NEAR(sim.model()->body_mass[core], r.root_body_density * volume, 1e-9);
  }
  config.robot.root_body_mass = lamarck::RootBodyMass::kModules;
  const Simulator sim(body, config);
  const int core = mj_name2id(sim.model(), mjOBJ_BODY, "core");
  EXPECT_NEAR(sim.model()->body_mass[core], modules, 1e-12);
}

TEST(SimulatorCache, OneCompiledModelPerBodyAndSettingsGivingTheSameResults) {
  const Config config = paperConfig();
  lamarck::SimulatorCache cache(2);
  const lamarck::RobotFile spider = example("spider");
  const lamarck::RobotFile snake = example("snake");
  const Body spider_body = Body::fromSpecs(spider.modules, config.robot.max_modules);
  const Body snake_body = Body::fromSpecs(snake.modules, config.robot.max_modules);
  const auto first = cache.get(spider_body, config, "d1");
  EXPECT_EQ(cache.get(spider_body, config, "d1"), first);
  EXPECT_EQ(cache.compiled(), 1U);
  EXPECT_NE(cache.get(spider_body, config, "d2"), first);  // other settings: another model
  EXPECT_EQ(cache.compiled(), 2U);
  cache.get(snake_body, config, "d1");  // a third entry pushes out the least recent
  EXPECT_EQ(cache.compiled(), 3U);
  EXPECT_NE(cache.get(spider_body, config, "d1"), first);
  EXPECT_EQ(cache.compiled(), 4U);
  lamarck::TaskConfig task = config.task;
  task.duration = 1.0;
  const Simulator fresh(spider_body, config);
  EXPECT_EQ(cache.get(spider_body, config, "d1")->evaluate({spider.brain}, task, 1).front().fitness,
            fresh.evaluate({spider.brain}, task, 1).front().fitness);
}

TEST(EvaluationQueue, SharedThreadsGiveEachCallerTheResultsOfItsOwnBatch) {
  Config config = paperConfig();
  config.task.duration = 1.0;
  const lamarck::RobotFile spider = example("spider");
  const lamarck::RobotFile snake = example("snake");
  auto spider_sim = std::make_shared<const Simulator>(Body::fromSpecs(spider.modules, 10), config);
  auto snake_sim = std::make_shared<const Simulator>(Body::fromSpecs(snake.modules, 10), config);
  const auto spider_batch = randomBatch(*spider_sim, 5, 3);
  const auto snake_batch = randomBatch(*snake_sim, 4, 4);
  const auto spider_alone = spider_sim->evaluate(spider_batch, config.task, 1);
  const auto snake_alone = snake_sim->evaluate(snake_batch, config.task, 1);
  lamarck::EvaluationQueue queue(2);
  EXPECT_EQ(queue.threads(), 2);
  std::vector<lamarck::EvaluationResult> spider_shared;
  std::thread other([&]() { spider_shared = queue.evaluate(spider_sim, spider_batch, config.task); });
  const auto snake_shared = queue.evaluate(snake_sim, snake_batch, config.task, 25.0);
  other.join();
  ASSERT_EQ(spider_shared.size(), spider_alone.size());
  ASSERT_EQ(snake_shared.size(), snake_alone.size());
  for (std::size_t k = 0; k < spider_alone.size(); ++k) {
    EXPECT_EQ(spider_shared[k].fitness, spider_alone[k].fitness) << k;
    EXPECT_EQ(spider_shared[k].core_positions, spider_alone[k].core_positions) << k;
  }
  for (std::size_t k = 0; k < snake_alone.size(); ++k) {
    EXPECT_EQ(snake_shared[k].fitness, snake_alone[k].fitness) << k;
    EXPECT_EQ(snake_shared[k].motion.samples(), 26U) << k;  // 0 to 1 s at 25 Hz
  }
  // A bad batch is refused before anything is queued, and the queue keeps serving.
  EXPECT_THROW(queue.evaluate(snake_sim, {{1.0, 2.0}}, config.task), std::invalid_argument);
  EXPECT_EQ(queue.evaluate(snake_sim, snake_batch, config.task).front().fitness, snake_alone.front().fitness);
  EXPECT_THROW(queue.evaluate(snake_sim, {}, config.task), std::invalid_argument);  // as Simulator::evaluate
}
