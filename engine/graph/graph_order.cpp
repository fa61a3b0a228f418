#include "graph/graph_order.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace eclat {

namespace {

// After Kahn's algorithm stalls, every remaining node has a remaining predecessor, so walking
// predecessors from any of them must revisit a node: the revisited stretch is a cycle.
std::vector<int> find_cycle(const std::vector<std::vector<int>>& predecessors, const std::vector<int>& in_degree) {
    int node_count = static_cast<int>(in_degree.size());
    auto remaining_predecessor = [&](int node) {
        int best = -1;
        for (int p : predecessors[node])
            if (in_degree[p] > 0 && (best < 0 || p < best)) best = p;
        return best;
    };
    int start = 0;
    while (start < node_count && in_degree[start] == 0) ++start;
    std::vector<int> position(node_count, -1);
    std::vector<int> walk;
    for (int node = start; position[node] < 0; node = remaining_predecessor(node)) {
        position[node] = static_cast<int>(walk.size());
        walk.push_back(node);
    }
    int repeated = remaining_predecessor(walk.back());
    std::vector<int> cycle(walk.begin() + position[repeated], walk.end());
    std::reverse(cycle.begin(), cycle.end());  // the walk went against the edges
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    return cycle;
}

}  // namespace

TopologicalOrder stable_topological_order(int node_count, const std::vector<std::pair<int, int>>& edges) {
    std::vector<std::vector<int>> successors(node_count), predecessors(node_count);
    std::vector<int> in_degree(node_count, 0);
    for (auto [before, after] : edges) {
        successors[before].push_back(after);
        predecessors[after].push_back(before);
        ++in_degree[after];
    }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    for (int node = 0; node < node_count; ++node)
        if (in_degree[node] == 0) ready.push(node);

    TopologicalOrder result;
    while (!ready.empty()) {
        int node = ready.top();
        ready.pop();
        result.order.push_back(node);
        for (int next : successors[node])
            if (--in_degree[next] == 0) ready.push(next);
    }
    if (static_cast<int>(result.order.size()) < node_count) {
        result.order.clear();
        result.cycle = find_cycle(predecessors, in_degree);
    }
    return result;
}

}  // namespace eclat
