// The one walk over a CPPN's link graph (network compilation, mutation and record checks all
// use it): a topological order, and the cycles it leaves behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lamarck_core/cppn_genome.hpp"

namespace lamarck {

/// Inputs and the bias: nodes that take no links.
inline bool isSource(CppnNodeKind kind) { return kind == CppnNodeKind::kInput || kind == CppnNodeKind::kBias; }

/// The node id of CPPN output `output`.
constexpr std::uint32_t outputId(int output) { return static_cast<std::uint32_t>(cppn::kNumInputs + output); }

/// Kahn's sort of a directed graph given as adjacency lists over node indices, always taking the
/// ready node of the lowest index, so that the order is fixed. Nodes on a cycle, or behind one,
/// are left out: the order holds every node exactly when the graph is acyclic.
std::vector<std::size_t> topologicalOrder(const std::vector<std::vector<std::size_t>>& children);

/// A cycle of the graph, starting at its lowest node and with that node repeated at the end, or
/// an empty vector when the graph is acyclic.
std::vector<std::size_t> findCycle(const std::vector<std::vector<std::size_t>>& children);

/// The adjacency lists of `links` over `nodes` (sorted by id; every link end must be a node).
std::vector<std::vector<std::size_t>> linkChildren(const std::vector<CppnNodeGene>& nodes,
                                                   const std::vector<CppnLinkGene>& links);

}  // namespace lamarck
