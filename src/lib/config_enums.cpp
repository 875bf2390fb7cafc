// The words of the configuration's options (enumNames), and the comparison of environments.
#include "lamarck_core/config.hpp"

namespace lamarck {

const std::vector<std::pair<CppnMutationOperator, std::string>>& enumNames(CppnMutationOperator*) {
  static const std::vector<std::pair<CppnMutationOperator, std::string>> names{
      {CppnMutationOperator::kMultiNeat, "multineat"}, {CppnMutationOperator::kUniform, "uniform"}};
  return names;
}

const std::vector<std::pair<BodyInertia, std::string>>& enumNames(BodyInertia*) {
  static const std::vector<std::pair<BodyInertia, std::string>> names{{BodyInertia::kExact, "exact"},
                                                                      {BodyInertia::kOriginal, "original"}};
  return names;
}

const std::vector<std::pair<StackedHinges, std::string>>& enumNames(StackedHinges*) {
  static const std::vector<std::pair<StackedHinges, std::string>> names{{StackedHinges::kSeparate, "separate"},
                                                                        {StackedHinges::kShared, "shared"}};
  return names;
}

const std::vector<std::pair<RootBodyMass, std::string>>& enumNames(RootBodyMass*) {
  static const std::vector<std::pair<RootBodyMass, std::string>> names{{RootBodyMass::kModules, "modules"},
                                                                       {RootBodyMass::kDensity, "density"}};
  return names;
}

const std::vector<std::pair<Integrator, std::string>>& enumNames(Integrator*) {
  static const std::vector<std::pair<Integrator, std::string>> names{
      {Integrator::kEuler, "Euler"}, {Integrator::kRk4, "RK4"}, {Integrator::kImplicit, "implicit"}};
  return names;
}

const std::vector<std::pair<CpgOutput, std::string>>& enumNames(CpgOutput*) {
  static const std::vector<std::pair<CpgOutput, std::string>> names{{CpgOutput::kTanh, "tanh"},
                                                                    {CpgOutput::kClip, "clip"}};
  return names;
}

const std::vector<std::pair<ControlTiming, std::string>>& enumNames(ControlTiming*) {
  static const std::vector<std::pair<ControlTiming, std::string>> names{{ControlTiming::kDelayed, "delayed"},
                                                                        {ControlTiming::kImmediate, "immediate"}};
  return names;
}

const std::vector<std::pair<CppnCrossover, std::string>>& enumNames(CppnCrossover*) {
  static const std::vector<std::pair<CppnCrossover, std::string>> names{{CppnCrossover::kNeat, "neat"},
                                                                        {CppnCrossover::kFirstParent, "first_parent"}};
  return names;
}

const std::vector<std::pair<OutputChoice, std::string>>& enumNames(OutputChoice*) {
  static const std::vector<std::pair<OutputChoice, std::string>> names{{OutputChoice::kHighest, "highest"},
                                                                       {OutputChoice::kLowest, "lowest"}};
  return names;
}

const std::vector<std::pair<RevdeTriples, std::string>>& enumNames(RevdeTriples*) {
  static const std::vector<std::pair<RevdeTriples, std::string>> names{{RevdeTriples::kPermutations, "permutations"},
                                                                       {RevdeTriples::kDistinct, "distinct"}};
  return names;
}

const std::vector<std::pair<ParentFitness, std::string>>& enumNames(ParentFitness*) {
  static const std::vector<std::pair<ParentFitness, std::string>> names{
      {ParentFitness::kBeforeLearning, "before_learning"}, {ParentFitness::kAfterLearning, "after_learning"}};
  return names;
}

const std::vector<std::pair<CppnBiasInput, std::string>>& enumNames(CppnBiasInput*) {
  static const std::vector<std::pair<CppnBiasInput, std::string>> names{{CppnBiasInput::kChainLength, "chain_length"},
                                                                        {CppnBiasInput::kConstant, "constant"}};
  return names;
}

const std::vector<std::pair<TaskKind, std::string>>& enumNames(TaskKind*) {
  static const std::vector<std::pair<TaskKind, std::string>> names{
      {TaskKind::kPointNavigation, "point_navigation"},
      {TaskKind::kUndirectedLocomotion, "undirected_locomotion"},
      {TaskKind::kDirectedLocomotion, "directed_locomotion"}};
  return names;
}

const std::vector<std::pair<InheritanceRule, std::string>>& enumNames(InheritanceRule*) {
  static const std::vector<std::pair<InheritanceRule, std::string>> names{
      {InheritanceRule::kFraction, "fraction"}, {InheritanceRule::kProbability, "probability"}};
  return names;
}

const std::vector<std::pair<EnvironmentKind, std::string>>& enumNames(EnvironmentKind*) {
  static const std::vector<std::pair<EnvironmentKind, std::string>> names{
      {EnvironmentKind::kFlat, "flat"}, {EnvironmentKind::kRough, "rough"}, {EnvironmentKind::kSlope, "slope"}};
  return names;
}

const std::vector<std::pair<EnvironmentSchedule, std::string>>& enumNames(EnvironmentSchedule*) {
  static const std::vector<std::pair<EnvironmentSchedule, std::string>> names{
      {EnvironmentSchedule::kStatic, "static"},
      {EnvironmentSchedule::kSwitch, "switch"},
      {EnvironmentSchedule::kAlternate, "alternate"},
      {EnvironmentSchedule::kRandom, "random"}};
  return names;
}

const std::vector<std::pair<SurvivorsInNewEnvironment, std::string>>& enumNames(SurvivorsInNewEnvironment*) {
  static const std::vector<std::pair<SurvivorsInNewEnvironment, std::string>> names{
      {SurvivorsInNewEnvironment::kKeep, "keep"}, {SurvivorsInNewEnvironment::kReevaluate, "reevaluate"}};
  return names;
}

bool EnvironmentConfig::operator==(const EnvironmentConfig& o) const {
  return kind == o.kind && friction == o.friction && seed == o.seed && amplitude == o.amplitude &&
         feature_size == o.feature_size && size == o.size && resolution == o.resolution && angle == o.angle &&
         direction == o.direction;
}

}  // namespace lamarck
