#include "lamarck_conversions/run_messages.hpp"

#include "lamarck_conversions/conversions.hpp"

namespace lamarck_conversions {

lamarck_msgs::CppnGenome genomeToMsg(const lamarck::CppnGenome& genome) {
  const lamarck::CppnGenomeRecord r = genome.toRecord();
  lamarck_msgs::CppnGenome msg;
  msg.node_ids = r.node_ids;
  msg.node_kinds = r.node_kinds;
  msg.node_activations = r.node_activations;
  msg.node_slopes = r.node_slopes;
  msg.link_innovations = r.link_innovations;
  msg.link_from = r.link_from;
  msg.link_to = r.link_to;
  msg.link_weights = r.link_weights;
  msg.link_enabled = r.link_enabled;
  return msg;
}

lamarck::CppnGenome genomeFromMsg(const lamarck_msgs::CppnGenome& msg) {
  lamarck::CppnGenomeRecord r;
  r.node_ids = msg.node_ids;
  r.node_kinds = msg.node_kinds;
  r.node_activations = msg.node_activations;
  r.node_slopes = msg.node_slopes;
  r.link_innovations = msg.link_innovations;
  r.link_from = msg.link_from;
  r.link_to = msg.link_to;
  r.link_weights = msg.link_weights;
  r.link_enabled = msg.link_enabled;
  return lamarck::CppnGenome::fromRecord(r);
}

lamarck_msgs::MorphologicalTraits traitsToMsg(const lamarck::MorphologicalTraits& traits) {
  lamarck_msgs::MorphologicalTraits msg;
  msg.branching = traits.branching;
  msg.limbs = traits.limbs;
  msg.length_of_limbs = traits.length_of_limbs;
  msg.coverage = traits.coverage;
  msg.joints = traits.joints;
  msg.proportion = traits.proportion;
  msg.size = traits.size;
  msg.symmetry = traits.symmetry;
  return msg;
}

lamarck_msgs::Individual individualToMsg(const lamarck::Individual& individual,
                                         const lamarck_msgs::Trajectory& trajectory) {
  lamarck_msgs::Individual msg;
  msg.id = individual.id;
  msg.generation = individual.generation;
  msg.parent_ids = individual.parents;
  msg.body_genome = genomeToMsg(individual.body_genome);
  msg.brain_grid_size = static_cast<std::uint32_t>(individual.brain.gridSize());
  msg.brain_genotype = individual.brain.values();
  msg.body = bodyToMsg(individual.body);
  msg.inherited = weightsToMsg(individual.inherited);
  const lamarck::LearningResult& r = individual.result;
  msg.learned = weightsToMsg(r.weights);
  msg.was_learned = r.learned;
  msg.fitness_before = r.fitness_before;
  msg.fitness_after = r.fitness_after;
  msg.evaluations = static_cast<std::uint32_t>(r.evaluations);
  msg.learning_curve = r.learning_curve;
  msg.trajectory = trajectory;
  msg.traits = traitsToMsg(individual.traits);
  msg.tree_distance_to_parent = individual.tree_distance_to_parent;
  msg.written_back = individual.written_back;
  msg.has_twin = individual.hasTwin() && individual.twin_fitness.has_value();
  if (msg.has_twin) {
    msg.twin = weightsToMsg(individual.twin);
    msg.fitness_twin = *individual.twin_fitness;
    msg.inheritance_gain = individual.inheritanceGain();
  }
  return msg;
}

lamarck::LearningResult learningFromResponse(const lamarck_msgs::Learn::Response& msg) {
  lamarck::LearningResult r;
  r.learned = msg.learned;
  r.weights = msg.weights.weights;
  r.fitness_before = msg.fitness_before;
  r.fitness_after = msg.fitness_after;
  r.evaluations = static_cast<int>(msg.evaluations);
  r.learning_curve = msg.best_fitness_history;
  return r;
}

lamarck::LearningResult learningFromMsg(const lamarck_msgs::Individual& msg) {
  lamarck::LearningResult r;
  r.learned = msg.was_learned;
  r.weights = msg.learned.weights;
  r.fitness_before = msg.fitness_before;
  r.fitness_after = msg.fitness_after;
  r.evaluations = static_cast<int>(msg.evaluations);
  r.learning_curve = msg.learning_curve;
  return r;
}

lamarck_msgs::Generation generationToMsg(const lamarck::GenerationSummary& summary, std::uint64_t evaluations,
                                         double wall_seconds) {
  lamarck_msgs::Generation msg;
  msg.index = summary.index;
  msg.population = summary.population;
  msg.offspring = summary.offspring;
  msg.best_fitness = summary.best_fitness;
  msg.mean_fitness = summary.mean_fitness;
  msg.median_fitness = summary.median_fitness;
  msg.mean_fitness_before = summary.mean_fitness_before;
  msg.mean_learning_delta = summary.mean_learning_delta;
  msg.evaluations = evaluations;
  msg.wall_seconds = wall_seconds;
  msg.diversity = summary.diversity;
  msg.mean_traits = traitsToMsg(summary.mean_traits);
  msg.mean_tree_distance_to_parent = summary.mean_tree_distance_to_parent;
  msg.environment = summary.environment;
  msg.survivors_reevaluated = summary.survivors_reevaluated;
  msg.reevaluated = summary.reevaluated;
  msg.reevaluated_fitness = summary.reevaluated_fitness;
  return msg;
}

std::vector<lamarck::EvaluationResult> resultsFromResponse(const lamarck_msgs::Evaluate::Response& res) {
  std::vector<lamarck::EvaluationResult> results(res.fitness.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    lamarck::EvaluationResult& r = results[k];
    r.fitness = res.fitness[k];
    r.targets_reached = k < res.targets_reached.size() ? static_cast<int>(res.targets_reached[k]) : 0;
    r.stable = k < res.stable.size() ? static_cast<bool>(res.stable[k]) : true;
    if (k < res.trajectories.size()) {
      const lamarck_msgs::Trajectory& t = res.trajectories[k];
      r.times = t.time;
      for (const auto& p : t.core) {
        r.core_positions.push_back({p.x, p.y, p.z});
      }
      if (!r.core_positions.empty()) {
        r.final_position = r.core_positions.back();
      }
    }
    if (k < res.motions.size()) {
      r.motion = motionFromMsg(res.motions[k]);
    }
  }
  return results;
}

}  // namespace lamarck_conversions
