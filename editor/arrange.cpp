// Arrange: columns by longest path to a node nothing depends on, order by the nodes fed, stacked by size.
#include "editor/arrange.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "editor/node_layout.h"

namespace editor {

namespace {

constexpr double kColumnGap = 80.0;  // between columns: room for the links' curves
constexpr double kRowGap = 30.0;     // between nodes of a column

struct Placed {
    double height = 0;
    double y = 0;        // top
    double original = 0; // y before arranging: breaks ties, keeps the user's order where it can
};

}  // namespace

std::vector<std::pair<std::string, std::array<double, 2>>> arrangeNodes(const graph::Graph& graph,
                                                                        const graph::NodeRegistry& registry,
                                                                        const ThumbnailShown& thumbnail) {
    const size_t count = graph.nodes.size();
    std::unordered_map<std::string, size_t> index;
    for (size_t i = 0; i < count; ++i) index.emplace(graph.nodes[i].id, i);
    std::vector<std::vector<size_t>> sources(count), dependents(count);
    for (size_t i = 0; i < count; ++i)
        for (const auto& input : graph.nodes[i].inputs)
            if (const graph::Link* link = graph::asLink(input.second))
                if (auto it = index.find(link->node); it != index.end() && it->second != i) {
                    sources[i].push_back(it->second);
                    dependents[it->second].push_back(i);
                }

    // Layer = longest path to a node nothing depends on (0: the output, loose ends), found from
    // those nodes upstream in topological order. Nodes on a cycle (an invalid graph) stay in layer 0.
    std::vector<int> layer(count, 0);
    std::vector<size_t> waiting(count), queue;
    for (size_t i = 0; i < count; ++i) {
        waiting[i] = dependents[i].size();
        if (waiting[i] == 0) queue.push_back(i);
    }
    for (size_t k = 0; k < queue.size(); ++k)
        for (size_t s : sources[queue[k]]) {
            layer[s] = std::max(layer[s], layer[queue[k]] + 1);
            if (--waiting[s] == 0) queue.push_back(s);
        }
    const int layers = count ? *std::max_element(layer.begin(), layer.end()) + 1 : 0;

    std::vector<Placed> placed(count);
    for (size_t i = 0; i < count; ++i) {
        const graph::Node& n = graph.nodes[i];
        const graph::NodeDefinition* def = registry.resolve(n);
        const NodeLayout l = layoutNode(n, def, def && !def->outputs.empty() && thumbnail(n, def));
        placed[i].height = l.max.y - l.min.y;
        placed[i].original = n.pos[1];
    }
    // Column by column from the right: each node sorted by the mean centre of the nodes it feeds
    // (already placed), stacked, and the stack centred on what it feeds.
    auto centre = [&](size_t i) { return placed[i].y + placed[i].height * 0.5; };
    std::vector<std::vector<size_t>> columns(static_cast<size_t>(layers));
    for (size_t i = 0; i < count; ++i) columns[static_cast<size_t>(layer[i])].push_back(i);
    std::vector<double> key(count, 0.0);
    for (int L = 0; L < layers; ++L) {
        std::vector<size_t>& column = columns[static_cast<size_t>(L)];
        for (size_t i : column) {
            double sum = 0;
            size_t fed = 0;
            for (size_t d : dependents[i])
                if (layer[d] < L) sum += centre(d), ++fed;
            key[i] = fed ? sum / static_cast<double>(fed) : placed[i].original;
        }
        std::stable_sort(column.begin(), column.end(), [&](size_t a, size_t b) {
            return key[a] != key[b] ? key[a] < key[b] : placed[a].original < placed[b].original;
        });
        double y = 0, wanted = 0;
        for (size_t i : column) {
            placed[i].y = y;
            y += placed[i].height + kRowGap;
            wanted += key[i];
        }
        const double height = y - kRowGap;
        const double shift = L == 0 ? -height * 0.5 : wanted / static_cast<double>(column.size()) - height * 0.5;
        for (size_t i : column) placed[i].y += shift;
    }

    // Keep the graph where it was: its top-left corner stays put.
    double minX = std::numeric_limits<double>::max(), minY = minX, newMinY = minX;
    for (size_t i = 0; i < count; ++i) {
        minX = std::min(minX, graph.nodes[i].pos[0]);
        minY = std::min(minY, graph.nodes[i].pos[1]);
        newMinY = std::min(newMinY, placed[i].y);
    }
    std::vector<std::pair<std::string, std::array<double, 2>>> out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const double x = minX + (layers - 1 - layer[i]) * (static_cast<double>(kNodeWidth) + kColumnGap);
        out.push_back({graph.nodes[i].id, {std::round(x), std::round(minY + placed[i].y - newMinY)}});
    }
    return out;
}

}  // namespace editor
