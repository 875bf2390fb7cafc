// body_variation: what the body genotype's variation does, measured over many random genomes.
//
//   body_variation sample [--config FILE] [--genomes N]     JSON Lines on stdout
//       For seed s = 1..N: a random genome as the evolver makes one (cppn.initial_mutations
//       mutations of the minimal genome, its own innovation database), one child by mutate(),
//       and both developed. Each line: seed, unchanged (the child's genome equals the parent's),
//       links_added, neurons_added, the hidden nodes' slopes, and both bodies (modules, bricks,
//       hinges, depth) with same_body (equal module trees).
//   body_variation compare FILE.jsonl [--config FILE]      one JSON object on stdout
//       FILE holds genomes in MultiNEAT's numbering with the queries their development made and
//       the bodies it gave (lines {"parent": GENOME, "parent_queries": [{"in": [...], "out":
//       [...]}], "parent_body": BODY}, as docs/paper_vs_code.md describes): each genome is
//       converted (MultiNEAT id k is node k - 1 here, its last input the bias), its CPPN is
//       evaluated at every recorded query and developed; the answer gives the largest output
//       difference and how many bodies differ.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cppn_genome.hpp"
#include "lamarck_core/develop.hpp"
#include "lamarck_core/random.hpp"

namespace {

nlohmann::json bodyJson(const lamarck::Body& body) {
  int depth = 0;
  for (const lamarck::Module& m : body.modules()) {
    depth = std::max(depth, m.depth);
  }
  return {{"n_modules", body.size()},
          {"bricks", body.count(lamarck::ModuleType::kBrick)},
          {"hinges", body.count(lamarck::ModuleType::kHinge)},
          {"depth", depth}};
}

bool sameBody(const lamarck::Body& a, const lamarck::Body& b) {
  const auto specs_a = a.specs();
  const auto specs_b = b.specs();
  return std::equal(specs_a.begin(), specs_a.end(), specs_b.begin(), specs_b.end(),
                    [](const lamarck::ModuleSpec& x, const lamarck::ModuleSpec& y) {
                      return x.type == y.type && x.rotation == y.rotation && x.parent == y.parent && x.slot == y.slot;
                    });
}

int sample(const lamarck::Config& config, int genomes) {
  for (int s = 1; s <= genomes; ++s) {
    lamarck::InnovationDatabase db;
    lamarck::Rng rng(lamarck::deriveSeed(static_cast<std::uint64_t>(s),
                                         {static_cast<std::uint64_t>(lamarck::RandomPurpose::kBodyGenome)}));
    const lamarck::CppnGenome parent = lamarck::CppnGenome::random(db, rng, config.cppn);
    lamarck::CppnGenome child = parent;
    const auto made = child.mutate(db, rng, config.cppn);
    const lamarck::Body parent_body = lamarck::developBody(parent, config.robot, config.cppn);
    const lamarck::Body child_body = lamarck::developBody(child, config.robot, config.cppn);
    nlohmann::json slopes = nlohmann::json::array();
    for (const lamarck::CppnNodeGene& n : parent.nodes()) {
      if (n.kind == lamarck::CppnNodeKind::kHidden) {
        slopes.push_back(n.slope);
      }
    }
    nlohmann::json line{
        {"seed", s},
        {"operator", made ? lamarck::mutationName(*made) : "none"},
        {"unchanged", child == parent},
        {"links_added", static_cast<int>(child.links().size()) - static_cast<int>(parent.links().size())},
        {"neurons_added", child.hiddenCount() - parent.hiddenCount()},
        {"parent_links", parent.links().size()},
        {"parent_hidden", parent.hiddenCount()},
        {"parent_slopes", slopes},
        {"parent_body", bodyJson(parent_body)},
        {"child_body", bodyJson(child_body)},
        {"same_body", sameBody(parent_body, child_body)},
    };
    std::cout << line.dump() << '\n';
  }
  return 0;
}

lamarck::CppnActivation activationOf(const std::string& name) {
  static const std::map<std::string, lamarck::CppnActivation> names{
      {"tanh", lamarck::CppnActivation::kTanh},
      {"signed_step", lamarck::CppnActivation::kSignedStep},
      {"signed_gauss", lamarck::CppnActivation::kSignedGauss},
      {"signed_sine", lamarck::CppnActivation::kSignedSine},
      {"linear", lamarck::CppnActivation::kLinear}};
  const auto it = names.find(name);
  if (it == names.end()) {
    throw std::invalid_argument("activation '" + name + "' has no counterpart here");
  }
  return it->second;
}

/// A MultiNEAT genome (ids from 1: inputs, the bias last of them, then outputs, then hidden) as
/// a genome here (ids from 0, the bias node 4).
lamarck::CppnGenome fromMultiNeat(const nlohmann::json& genome) {
  lamarck::CppnGenomeRecord r;
  for (const auto& n : genome.at("nodes")) {
    const auto id = n.at("id").get<std::uint32_t>() - 1;
    const std::string type = n.at("type").get<std::string>();
    const lamarck::CppnNodeKind kind = type == "input"    ? lamarck::CppnNodeKind::kInput
                                       : type == "bias"   ? lamarck::CppnNodeKind::kBias
                                       : type == "output" ? lamarck::CppnNodeKind::kOutput
                                                          : lamarck::CppnNodeKind::kHidden;
    r.node_ids.push_back(id);
    r.node_kinds.push_back(static_cast<std::uint8_t>(kind));
    // Inputs carry no activation in MultiNEAT; here they are linear.
    const bool source = kind == lamarck::CppnNodeKind::kInput || kind == lamarck::CppnNodeKind::kBias;
    r.node_activations.push_back(static_cast<std::uint8_t>(source ? lamarck::CppnActivation::kLinear
                                                                  : activationOf(n.at("act").get<std::string>())));
    r.node_slopes.push_back(n.at("a").get<double>());
  }
  for (const auto& l : genome.at("links")) {
    // Innovation numbers matter only to crossover, and MultiNEAT's can repeat the minimal
    // genome's (its database starts at 1 too): the links are numbered by position instead.
    r.link_innovations.push_back(static_cast<std::uint32_t>(r.link_innovations.size()));
    r.link_from.push_back(l.at("from").get<std::uint32_t>() - 1);
    r.link_to.push_back(l.at("to").get<std::uint32_t>() - 1);
    r.link_weights.push_back(l.at("w").get<double>());
    r.link_enabled.push_back(1);
  }
  return lamarck::CppnGenome::fromRecord(r);
}

/// The modules of a body as (type, rotation, cell in the original code's frame), for comparing
/// bodies whatever the order of their modules.
std::multiset<std::tuple<std::string, int, int, int, int>> moduleSet(const lamarck::Body& body) {
  std::multiset<std::tuple<std::string, int, int, int, int>> set;
  for (const lamarck::Module& m : body.modules()) {
    // The original's frame: this body's cell (x, y, z) is its (y, -x, z).
    set.emplace(lamarck::moduleTypeName(m.type), m.rotation, m.grid[1], -m.grid[0], m.grid[2]);
  }
  return set;
}

std::multiset<std::tuple<std::string, int, int, int, int>> moduleSet(const nlohmann::json& body) {
  std::multiset<std::tuple<std::string, int, int, int, int>> set;
  for (const auto& m : body.at("modules")) {
    const auto& p = m.at("pos");
    set.emplace(m.at("type").get<std::string>(), m.at("rotation").get<int>(), p.at(0).get<int>(), p.at(1).get<int>(),
                p.at(2).get<int>());
  }
  return set;
}

int compare(const lamarck::Config& config, const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  double largest = 0.0;
  long queries = 0;
  int genomes = 0;
  int bodies_differ = 0;
  int first_differing_seed = -1;
  int not_convertible = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) {
      continue;
    }
    const nlohmann::json record = nlohmann::json::parse(line);
    std::optional<lamarck::CppnGenome> converted;
    try {
      converted = fromMultiNeat(record.at("parent"));
    } catch (const std::invalid_argument&) {
      // MultiNEAT's innovation database starts its node ids at 1, where the minimal genome's
      // own already are, so the first splits of a run can make a hidden node with the id of an
      // input or output: such genomes have no counterpart here.
      ++not_convertible;
      continue;
    }
    const lamarck::CppnGenome& genome = *converted;
    const lamarck::CppnNetwork network = genome.network();
    for (const auto& q : record.at("parent_queries")) {
      const auto& i = q.at("in");
      const lamarck::CppnOutputs out = network.evaluate(lamarck::cppnInputs(
          i.at(1).get<double>(), i.at(2).get<double>(), i.at(3).get<double>(), i.at(4).get<double>()));
      for (std::size_t k = 0; k < out.size(); ++k) {
        largest = std::max(largest, std::abs(out[k] - q.at("out").at(k).get<double>()));
      }
      ++queries;
    }
    const lamarck::Body body = lamarck::developBody(genome, config.robot, config.cppn);
    if (moduleSet(body) != moduleSet(record.at("parent_body"))) {
      ++bodies_differ;
      if (first_differing_seed < 0) {
        first_differing_seed = record.value("seed", -1);
      }
    }
    ++genomes;
  }
  std::cout << nlohmann::json{{"genomes", genomes},
                              {"not_convertible", not_convertible},
                              {"queries", queries},
                              {"largest_output_difference", largest},
                              {"bodies_differ", bodies_differ},
                              {"first_differing_seed", first_differing_seed}}
                   .dump(2)
            << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"What the body genotype's variation does, over many random genomes"};
  app.require_subcommand(1);
  std::string config_path;
  int genomes = 10000;
  std::string multineat_file;
  CLI::App* sample_cmd = app.add_subcommand("sample", "random genomes, one mutated child each, both developed");
  sample_cmd->add_option("--config", config_path, "experiment file (default: the paper's)");
  sample_cmd->add_option("--genomes", genomes, "number of genomes (seeds 1..N)")->check(CLI::PositiveNumber);
  CLI::App* compare_cmd = app.add_subcommand("compare", "evaluate and develop genomes recorded from MultiNEAT");
  compare_cmd->add_option("file", multineat_file, "JSON Lines of MultiNEAT genomes")->required();
  compare_cmd->add_option("--config", config_path, "experiment file (default: the paper's code's)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (config_path.empty()) {
      config_path = lamarck_conversions::defaultConfigPath();
    }
    const lamarck::Config config = lamarck::loadConfig(config_path);
    if (*sample_cmd) {
      return sample(config, genomes);
    }
    return compare(config, multineat_file);
  } catch (const std::exception& e) {
    std::cerr << "body_variation: " << e.what() << '\n';
    return 1;
  }
}
