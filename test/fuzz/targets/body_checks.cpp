#include "body_checks.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/morphology.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

namespace lamarck_fuzz {

namespace {

bool inUnitInterval(double v) { return v >= 0.0 && v <= 1.0; }

void checkTraits(const lamarck::Body& body) {
  const lamarck::MorphologicalTraits t = lamarck::morphologicalTraits(body);
  require(t.module_count == static_cast<int>(body.size()), "traits: module_count is not the body's size");
  require(t.hinge_count == static_cast<int>(body.hinges().size()), "traits: hinge_count is not the hinge count");
  for (const double v : {t.branching, t.limbs, t.length_of_limbs, t.coverage, t.joints, t.proportion, t.symmetry,
                         t.xy_symmetry, t.xz_symmetry, t.yz_symmetry}) {
    require(inUnitInterval(v), "traits: a trait is outside [0, 1]");
  }
  require(t.depth >= 1 && t.width >= 1 && t.height >= 1, "traits: an empty bounding box");
}

void checkTrees(const lamarck::Body& body) {
  for (const auto labels : {lamarck::BodyTreeLabels::kTypeAndRotation, lamarck::BodyTreeLabels::kTypeRotationAndSlot,
                            lamarck::BodyTreeLabels::kRevolve2WithEmptySlots}) {
    const lamarck::LabelledTree tree = lamarck::bodyTree(body, labels);
    lamarck::validateTree(tree);
    if (labels != lamarck::BodyTreeLabels::kRevolve2WithEmptySlots) {
      require(tree.size() == body.size(), "bodyTree: not one node per module");
    }
    const lamarck::LabelledTree again = lamarck::parseBracketTree(lamarck::toBracket(tree));
    require(again.labels == tree.labels && again.children == tree.children, "bracket notation does not round-trip");
    require(lamarck::treeEditDistance(tree, again) == 0, "tree edit distance of a tree to itself is not 0");
  }
  // The distance to the smallest body is the number of modules to delete.
  const lamarck::Body core = lamarck::Body::fromSpecs({lamarck::ModuleSpec{}}, 1);
  require(lamarck::bodyTreeEditDistance(body, core) == static_cast<int>(body.size()) - 1,
          "tree edit distance to a lone core is not the module count minus 1");
}

void checkCpg(const lamarck::Body& body, const std::vector<double>& brain) {
  const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(body, lamarck::CpgConfig{}.neighbour_distance);
  require(layout.oscillatorCount() == static_cast<int>(body.hinges().size()), "CPG: not one oscillator per hinge");
  require(layout.couplingParameters().size() == layout.couplings().size(), "CPG: a coupling without a weight");
  for (const int p : layout.oscillatorParameters()) {
    require(p >= 0 && p < layout.parameterCount(), "CPG: an oscillator weight index out of range");
  }
  for (const int p : layout.couplingParameters()) {
    require(p >= 0 && p < layout.parameterCount(), "CPG: a coupling weight index out of range");
  }
  const std::vector<double> zeros(static_cast<std::size_t>(layout.parameterCount()), 0.0);
  require(lamarck::checkWeights(layout, zeros).empty(), "CPG: a zero weight vector of the right length is refused");
  const std::string problem = lamarck::checkWeights(layout, brain);
  if (problem.empty()) {
    lamarck::CpgNetwork network(layout, brain, lamarck::CpgConfig{}.initial_state);
    network.step(0.2);
  }
}

}  // namespace

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
  }
}

void exerciseBody(const lamarck::Body& body, const std::vector<double>& brain) {
  require(body.size() >= 1 && body.module(0).type == lamarck::ModuleType::kCore, "body: the core is not first");
  const lamarck::Body again = lamarck::Body::fromSpecs(body.specs(), kMaxModules);
  require(again.size() == body.size() && again.hinges() == body.hinges(), "body: specs() does not round-trip");
  for (std::size_t i = 0; i < body.size(); ++i) {
    require(again.modules()[i].grid == body.modules()[i].grid, "body: specs() round-trip moves a module");
  }
  checkCpg(body, brain);
  const std::string xml = lamarck::buildMjcf(body, lamarck::RobotConfig{}, lamarck::PhysicsConfig{});
  require(xml.find("<mujoco") != std::string::npos, "MJCF: no <mujoco> element");
  checkTraits(body);
  checkTrees(body);
}

bool buildAndExercise(const std::vector<lamarck::ModuleSpec>& specs, const std::vector<double>& brain) {
  std::optional<lamarck::Body> body;
  try {
    body.emplace(lamarck::Body::fromSpecs(specs, kMaxModules));
  } catch (const std::invalid_argument&) {
    return false;
  }
  exerciseBody(*body, brain);
  return true;
}

}  // namespace lamarck_fuzz
