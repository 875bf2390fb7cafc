// body_measures < REQUEST.json > ANSWER.json
//
// The morphology of recorded bodies, for bags made before the evolver recorded it: reads one
// JSON object {"bodies": {"ID": [[type, rotation, parent, slot], ...], ...}, "pairs": [[ID, ID],
// ...], "populations": [[ID, ...], ...]} and writes {"traits": {"ID": {"branching": ..., ...}},
// "distances": [...], "diversity": [...]}: the eight traits of every body, the tree edit
// distance of every pair (type and rotation labels), and the diversity of every population.
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_core/morphology.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

namespace {

lamarck::Body bodyFromJson(const nlohmann::json& modules) {
  std::vector<lamarck::ModuleSpec> specs;
  for (const auto& m : modules) {
    specs.push_back(
        lamarck::ModuleSpec{m.at(0).get<int>(), m.at(1).get<int>(), m.at(2).get<int>(), m.at(3).get<int>()});
  }
  return lamarck::Body::fromSpecs(specs, static_cast<int>(specs.size()));
}

nlohmann::json traitsToJson(const lamarck::MorphologicalTraits& t) {
  return {{"branching", t.branching}, {"limbs", t.limbs},      {"length_of_limbs", t.length_of_limbs},
          {"coverage", t.coverage},   {"joints", t.joints},    {"proportion", t.proportion},
          {"size", t.size},           {"symmetry", t.symmetry}};
}

}  // namespace

int main(int argc, char** argv) {
  if (lamarck_conversions::printHelpIfAsked(
          argc, argv,
          "usage: body_measures < REQUEST.json > ANSWER.json\n"
          "The eight morphological traits of bodies, the tree edit distances of pairs and the diversity of\n"
          "populations, as JSON (see the head of lamarck_evolution/src/body_measures_main.cpp).\n")) {
    return 0;
  }
  try {
    const nlohmann::json request = nlohmann::json::parse(std::cin);
    std::map<std::string, lamarck::Body> bodies;
    nlohmann::json answer{{"traits", nlohmann::json::object()},
                          {"distances", nlohmann::json::array()},
                          {"diversity", nlohmann::json::array()}};
    for (const auto& [id, modules] : request.at("bodies").items()) {
      try {
        const lamarck::Body body = bodyFromJson(modules);
        answer["traits"][id] = traitsToJson(lamarck::morphologicalTraits(body));
        bodies.emplace(id, body);
      } catch (const std::exception& e) {
        throw std::invalid_argument("body " + id + ": " + e.what());
      }
    }
    const auto body = [&bodies](const nlohmann::json& id) -> const lamarck::Body& {
      const std::string key = id.is_string() ? id.get<std::string>() : std::to_string(id.get<long long>());
      const auto it = bodies.find(key);
      if (it == bodies.end()) {
        throw std::invalid_argument("no body " + key + " in the request");
      }
      return it->second;
    };
    for (const auto& pair : request.value("pairs", nlohmann::json::array())) {
      answer["distances"].push_back(lamarck::bodyTreeEditDistance(body(pair.at(0)), body(pair.at(1))));
    }
    for (const auto& population : request.value("populations", nlohmann::json::array())) {
      std::vector<const lamarck::Body*> members;
      for (const auto& id : population) {
        members.push_back(&body(id));
      }
      answer["diversity"].push_back(lamarck::morphologicalDiversity(members));
    }
    std::cout << answer.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "body_measures: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
