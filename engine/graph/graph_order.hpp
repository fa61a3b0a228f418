#pragma once
// Stable topological sort over node indices, reporting a cycle instead of an order when the
// edges have one.
#include <utility>
#include <vector>

namespace eclat {

struct TopologicalOrder {
    std::vector<int> order;  // every node, each after all its predecessors; empty if cyclic
    std::vector<int> cycle;  // a cycle in edge direction, smallest node first; empty if acyclic
};

// Kahn's algorithm taking the smallest ready index first, so nodes the edges leave unordered keep
// their index order (declaration order for passes): the same input always runs the same way.
// Edges are (before, after).
TopologicalOrder stable_topological_order(int node_count, const std::vector<std::pair<int, int>>& edges);

}  // namespace eclat
