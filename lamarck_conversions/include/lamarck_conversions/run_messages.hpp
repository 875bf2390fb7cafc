// Conversions between the core's results and the messages of a run: the genomes, traits,
// individuals and generations the evolver records, and the results of Learn and Evaluate
// responses.
#pragma once

#include <lamarck_msgs/CppnGenome.h>
#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/Generation.h>
#include <lamarck_msgs/Individual.h>
#include <lamarck_msgs/Learn.h>
#include <lamarck_msgs/MorphologicalTraits.h>
#include <lamarck_msgs/Trajectory.h>

#include <cstdint>
#include <vector>

#include "lamarck_core/cppn_genome.hpp"
#include "lamarck_core/evolution.hpp"
#include "lamarck_core/morphology.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck_conversions {

/// The eight traits as a message.
lamarck_msgs::MorphologicalTraits traitsToMsg(const lamarck::MorphologicalTraits& traits);
/// Conversions between the core's individuals and the recorded messages.
lamarck_msgs::Individual individualToMsg(const lamarck::Individual& individual,
                                         const lamarck_msgs::Trajectory& trajectory);
lamarck::LearningResult learningFromMsg(const lamarck_msgs::Individual& msg);
/// What a Learn response says of a newborn's learning.
lamarck::LearningResult learningFromResponse(const lamarck_msgs::Learn::Response& msg);
lamarck_msgs::CppnGenome genomeToMsg(const lamarck::CppnGenome& genome);
lamarck::CppnGenome genomeFromMsg(const lamarck_msgs::CppnGenome& msg);
lamarck_msgs::Generation generationToMsg(const lamarck::GenerationSummary& summary, std::uint64_t evaluations,
                                         double wall_seconds);
/// The result of one server's Evaluate response as core results (fitness, path, motion).
std::vector<lamarck::EvaluationResult> resultsFromResponse(const lamarck_msgs::Evaluate::Response& res);

}  // namespace lamarck_conversions
