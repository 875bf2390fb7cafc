// Innovation numbers and hidden-node ids of one run's CPPN genomes, and their record for a
// resumed run.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "lamarck_core/cppn_genes.hpp"

namespace lamarck {

/// The state of an InnovationDatabase as flat arrays, for saving a run and resuming it.
struct InnovationRecord {
  std::vector<std::uint32_t> link_innovations;
  std::vector<std::uint32_t> link_from;
  std::vector<std::uint32_t> link_to;
  std::vector<std::uint32_t> split_from;  ///< split k made node split_node[k] on link
  std::vector<std::uint32_t> split_to;    ///< (split_from[k], split_to[k])
  std::vector<std::uint32_t> split_node;
  std::uint32_t next_innovation = 0;
  std::uint32_t next_node_id = cppn::kFirstHiddenId;
};

/// Innovation numbers and hidden-node ids of one run. Not thread-safe: mutate genomes one after
/// another in a fixed order, so that a run's numbers do not depend on scheduling.
class InnovationDatabase {
 public:
  InnovationDatabase() = default;

  /// The innovation number of link (from, to): the one given before, or a new one.
  std::uint32_t linkInnovation(std::uint32_t from, std::uint32_t to);

  /// The id of the hidden node made by splitting link (from, to): the first id made before by
  /// such a split that the genome does not hold yet (has_node), else a new one.
  std::uint32_t splitNode(std::uint32_t from, std::uint32_t to, const std::function<bool(std::uint32_t)>& has_node);

  /// The innovation of link (from, to) if it was ever given.
  std::optional<std::uint32_t> findLink(std::uint32_t from, std::uint32_t to) const;
  /// The link (from, to) whose split made hidden node `node`, if a split made it.
  std::optional<std::pair<std::uint32_t, std::uint32_t>> splitOrigin(std::uint32_t node) const;

  std::uint32_t nextInnovation() const { return next_innovation_; }
  std::uint32_t nextNodeId() const { return next_node_id_; }

  InnovationRecord toRecord() const;
  /// Throws std::invalid_argument naming the problem.
  static InnovationDatabase fromRecord(const InnovationRecord& record);

 private:
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> links_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> splits_;
  std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> origins_;  ///< node -> split link
  std::uint32_t next_innovation_ = 0;
  std::uint32_t next_node_id_ = cppn::kFirstHiddenId;
};

}  // namespace lamarck
