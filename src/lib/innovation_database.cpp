// Innovation numbers and hidden-node ids of one run (InnovationDatabase), and their record.
#include "lamarck_core/innovation_database.hpp"

#include <set>
#include <stdexcept>

namespace lamarck {

namespace {

[[noreturn]] void rejectInnovations(const std::string& what) {
  throw std::invalid_argument("invalid innovation database: " + what);
}

}  // namespace

std::uint32_t InnovationDatabase::linkInnovation(std::uint32_t from, std::uint32_t to) {
  const auto [it, inserted] = links_.emplace(std::make_pair(from, to), next_innovation_);
  if (inserted) {
    ++next_innovation_;
  }
  return it->second;
}

std::uint32_t InnovationDatabase::splitNode(std::uint32_t from, std::uint32_t to,
                                            const std::function<bool(std::uint32_t)>& has_node) {
  std::vector<std::uint32_t>& made = splits_[std::make_pair(from, to)];
  for (std::uint32_t id : made) {
    if (!has_node(id)) {
      return id;
    }
  }
  // A genome can hold the node of an earlier split of this link and the link itself again (the
  // link re-added, or inherited enabled from a parent that never split it); then it needs a
  // further node.
  const std::uint32_t id = next_node_id_++;
  made.push_back(id);
  origins_[id] = std::make_pair(from, to);
  return id;
}

std::optional<std::pair<std::uint32_t, std::uint32_t>> InnovationDatabase::splitOrigin(std::uint32_t node) const {
  const auto it = origins_.find(node);
  if (it == origins_.end()) {
    return std::nullopt;
  }
  return it->second;
}

std::optional<std::uint32_t> InnovationDatabase::findLink(std::uint32_t from, std::uint32_t to) const {
  const auto it = links_.find(std::make_pair(from, to));
  if (it == links_.end()) {
    return std::nullopt;
  }
  return it->second;
}

InnovationRecord InnovationDatabase::toRecord() const {
  InnovationRecord r;
  for (const auto& [key, innovation] : links_) {
    r.link_from.push_back(key.first);
    r.link_to.push_back(key.second);
    r.link_innovations.push_back(innovation);
  }
  for (const auto& [key, nodes] : splits_) {
    for (std::uint32_t node : nodes) {
      r.split_from.push_back(key.first);
      r.split_to.push_back(key.second);
      r.split_node.push_back(node);
    }
  }
  r.next_innovation = next_innovation_;
  r.next_node_id = next_node_id_;
  return r;
}

InnovationDatabase InnovationDatabase::fromRecord(const InnovationRecord& r) {
  if (r.link_from.size() != r.link_innovations.size() || r.link_to.size() != r.link_innovations.size()) {
    rejectInnovations("link_innovations, link_from and link_to differ in length");
  }
  if (r.split_to.size() != r.split_from.size() || r.split_node.size() != r.split_from.size()) {
    rejectInnovations("split_from, split_to and split_node differ in length");
  }
  if (r.next_node_id < cppn::kFirstHiddenId) {
    rejectInnovations("next_node_id " + std::to_string(r.next_node_id) + " is below the first hidden id " +
                      std::to_string(cppn::kFirstHiddenId));
  }
  InnovationDatabase db;
  std::set<std::uint32_t> innovations;
  for (std::size_t i = 0; i < r.link_innovations.size(); ++i) {
    const std::uint32_t innovation = r.link_innovations[i];
    if (innovation >= r.next_innovation) {
      rejectInnovations("link innovation " + std::to_string(innovation) + " is not below next_innovation " +
                        std::to_string(r.next_innovation));
    }
    if (!innovations.insert(innovation).second) {
      rejectInnovations("link innovation " + std::to_string(innovation) + " is given twice");
    }
    if (!db.links_.emplace(std::make_pair(r.link_from[i], r.link_to[i]), innovation).second) {
      rejectInnovations("link " + std::to_string(r.link_from[i]) + " -> " + std::to_string(r.link_to[i]) +
                        " has two innovation numbers");
    }
  }
  std::set<std::uint32_t> nodes;
  for (std::size_t i = 0; i < r.split_node.size(); ++i) {
    const std::uint32_t node = r.split_node[i];
    if (node < cppn::kFirstHiddenId || node >= r.next_node_id) {
      rejectInnovations("split node id " + std::to_string(node) + " is outside the hidden ids " +
                        std::to_string(cppn::kFirstHiddenId) + ".." + std::to_string(r.next_node_id) + ")");
    }
    if (!nodes.insert(node).second) {
      rejectInnovations("split node id " + std::to_string(node) + " is given twice");
    }
    db.splits_[std::make_pair(r.split_from[i], r.split_to[i])].push_back(node);
    db.origins_[node] = std::make_pair(r.split_from[i], r.split_to[i]);
  }
  db.next_innovation_ = r.next_innovation;
  db.next_node_id_ = r.next_node_id;
  return db;
}

}  // namespace lamarck
