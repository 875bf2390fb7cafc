// Exact ordered tree edit distance with unit costs, and the labelled trees of robot bodies.
//
// The distance between two ordered labelled trees is the least number of node deletions,
// insertions and relabellings that turn one into the other. Deleting a node puts its children in
// its place, in order; inserting a node adopts a run of consecutive siblings. Each operation costs
// 1, and relabelling a node to the label it already has costs 0. With these unit costs the result
// equals what the Python `apted` package computes with its default Config.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"

namespace lamarck {

/// An ordered labelled tree. Node 0 is the root; children[i] lists the children of node i from
/// left to right. Every other node is the child of exactly one node, so a tree is never empty.
struct LabelledTree {
  std::vector<std::string> labels;
  std::vector<std::vector<int>> children;

  std::size_t size() const { return labels.size(); }
};

/// Throws std::invalid_argument, naming the problem, unless `tree` is a tree rooted at node 0:
/// at least one node, one child list per label, child indices in range, and every node other
/// than the root the child of exactly one node and reachable from the root.
void validateTree(const LabelledTree& tree);

/// Parses APTED's bracket notation, e.g. "{a{b}{c}}": '{', a label, the children in order, '}'.
/// A label is every character between the opening brace and the next brace, kept verbatim
/// (spaces included), and may be empty: "{a {b}}" has the root label "a ". Whitespace after a
/// closing brace and around the whole tree is ignored; any other text after a child is an error.
/// Nodes are numbered in preorder. Throws std::invalid_argument with the 0-based position of the
/// problem on empty input, a missing '{', unbalanced braces, text after a child, or text after
/// the root closes.
LabelledTree parseBracketTree(const std::string& text);

/// The bracket notation of a tree, without whitespace; parseBracketTree inverts it. Throws
/// std::invalid_argument if the tree is invalid or a label contains a brace.
std::string toBracket(const LabelledTree& tree);

/// How bodyTree labels and orders the nodes of a body.
enum class BodyTreeLabels {
  /// One node per module, labelled "core", "brick", "brick90", "hinge" or "hinge90" (rotated
  /// modules get "90"), children in slot order (body.hpp's slot numbers). Empty slots are not
  /// represented, so which slot a child uses is lost whenever that is not implied by the order:
  /// a core with one brick at the front and a core with one brick at the right give the same tree.
  kTypeAndRotation,
  /// As kTypeAndRotation, but every module other than the core also names the slot of its parent
  /// it is attached to, e.g. "hinge90@left", so that moving a module to another slot costs 1.
  kTypeRotationAndSlot,
  /// The trees of the authors' analysis (compute_treedist_v1/v2.py, body_to_tree_recur): labels
  /// "c", "b", "a" (core, brick, active hinge) without rotation, and every slot a child node, an empty
  /// one as a leaf "e". Children follow Revolve2's slot indices: core front, right, back, left;
  /// brick front, right, left (body.hpp numbers brick slots front, left, right); hinge attachment.
  kRevolve2WithEmptySlots,
};

/// The labelled tree of a body, nodes numbered in preorder (not by module index).
LabelledTree bodyTree(const Body& body, BodyTreeLabels labels = BodyTreeLabels::kTypeAndRotation);

/// Exact ordered tree edit distance with unit costs, by Zhang and Shasha's keyroot algorithm
/// (SIAM J. Comput. 18(6), 1989). Time O(|a| |b| min(depth(a), leaves(a)) min(depth(b), leaves(b))),
/// at worst O(|a|^2 |b|^2); memory O(|a| |b|). A metric: symmetric, 0 only between equal trees,
/// and obeying the triangle inequality. Throws std::invalid_argument if either tree is invalid.
int treeEditDistance(const LabelledTree& a, const LabelledTree& b);

/// treeEditDistance(bodyTree(a, labels), bodyTree(b, labels)).
int bodyTreeEditDistance(const Body& a, const Body& b, BodyTreeLabels labels = BodyTreeLabels::kTypeAndRotation);

/// Morphological diversity: the mean tree edit distance (default labels) over all pairs of the
/// bodies; 0 for fewer than two.
double morphologicalDiversity(const std::vector<const Body*>& bodies);

}  // namespace lamarck
