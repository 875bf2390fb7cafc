#include "cppn_graph.hpp"

#include <algorithm>
#include <set>

namespace lamarck {

std::vector<std::size_t> topologicalOrder(const std::vector<std::vector<std::size_t>>& children) {
  std::vector<int> pending(children.size(), 0);
  for (const auto& list : children) {
    for (std::size_t to : list) {
      ++pending[to];
    }
  }
  std::set<std::size_t> ready;
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (pending[i] == 0) {
      ready.insert(i);
    }
  }
  std::vector<std::size_t> order;
  order.reserve(children.size());
  while (!ready.empty()) {
    const std::size_t i = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(i);
    for (std::size_t to : children[i]) {
      if (--pending[to] == 0) {
        ready.insert(to);
      }
    }
  }
  return order;
}

std::vector<std::size_t> findCycle(const std::vector<std::vector<std::size_t>>& children) {
  const std::size_t n = children.size();
  std::vector<bool> sorted(n, false);
  for (std::size_t i : topologicalOrder(children)) {
    sorted[i] = true;
  }
  // Every node the sort left out has a predecessor it also left out: walking back from one
  // through such predecessors must come round to a node it has seen, and that loop is a cycle.
  std::vector<std::size_t> lowest_parent(n, n);
  for (std::size_t from = 0; from < n; ++from) {
    for (std::size_t to : children[from]) {
      if (!sorted[from] && !sorted[to]) {
        lowest_parent[to] = std::min(lowest_parent[to], from);
      }
    }
  }
  const auto start = std::find(sorted.begin(), sorted.end(), false);
  if (start == sorted.end()) {
    return {};
  }
  std::vector<std::size_t> step_of(n, n);
  std::vector<std::size_t> walk;
  for (auto node = static_cast<std::size_t>(start - sorted.begin()); step_of[node] == n; node = lowest_parent[node]) {
    step_of[node] = walk.size();
    walk.push_back(node);
  }
  // The walk went against the links: the cycle is its tail from the node met again, reversed.
  const std::size_t again = lowest_parent[walk.back()];
  std::vector<std::size_t> cycle(walk.begin() + static_cast<std::ptrdiff_t>(step_of[again]), walk.end());
  std::reverse(cycle.begin(), cycle.end());
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  cycle.push_back(cycle.front());
  return cycle;
}

std::vector<std::vector<std::size_t>> linkChildren(const std::vector<CppnNodeGene>& nodes,
                                                   const std::vector<CppnLinkGene>& links) {
  const auto indexOf = [&nodes](std::uint32_t id) {
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                                     [](const CppnNodeGene& node, std::uint32_t v) { return node.id < v; });
    return static_cast<std::size_t>(it - nodes.begin());
  };
  std::vector<std::vector<std::size_t>> children(nodes.size());
  for (const CppnLinkGene& link : links) {
    children[indexOf(link.from)].push_back(indexOf(link.to));
  }
  return children;
}

}  // namespace lamarck
