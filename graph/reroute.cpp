// Reroute insertion: a reroute node per source output, its readers relinked through it.
#include "graph/reroute.h"

#include <algorithm>
#include <set>
#include <utility>

namespace graph {

CommandPtr insertReroutes(const Graph& graph, const std::vector<RerouteCrossing>& crossings, std::vector<std::string>* newIds) {
    struct Gathered {
        std::array<double, 2> sum{0.0, 0.0};
        std::vector<const RerouteCrossing*> links;
    };
    // Keyed by the source output, in the order first crossed (the map's order would be the ids').
    std::vector<std::pair<Link, Gathered>> sources;
    std::set<std::pair<std::string, std::string>> seen;  // an input crossed twice is rerouted once
    for (const RerouteCrossing& c : crossings) {
        const Node* node = graph.find(c.node);
        const InputValue* value = node ? node->input(c.input) : nullptr;
        const Link* link = value ? asLink(*value) : nullptr;
        if (!link || !seen.insert({c.node, c.input}).second) continue;
        auto it = std::find_if(sources.begin(), sources.end(), [&](const auto& s) { return s.first == *link; });
        if (it == sources.end()) it = sources.insert(sources.end(), {*link, Gathered{}});
        it->second.sum = {it->second.sum[0] + c.at[0], it->second.sum[1] + c.at[1]};
        it->second.links.push_back(&c);
    }
    if (sources.empty()) return nullptr;
    std::vector<CommandPtr> steps;
    std::set<std::string> taken;
    for (const auto& [source, gathered] : sources) {
        std::string id = graph.uniqueId("reroute");
        for (int k = 2; taken.count(id); ++k) id = graph.uniqueId("reroute_" + std::to_string(k));
        taken.insert(id);
        Node reroute;
        reroute.id = id;
        reroute.type = kRerouteType;
        const double n = static_cast<double>(gathered.links.size());
        reroute.pos = {gathered.sum[0] / n, gathered.sum[1] / n};
        reroute.setInput("in", source);
        steps.push_back(addNode(std::move(reroute)));
        for (const RerouteCrossing* c : gathered.links) steps.push_back(connect(id, "out", c->node, c->input));
        if (newIds) newIds->push_back(id);
    }
    return group(sources.size() == 1 ? "reroute" : "reroutes", std::move(steps));
}

}  // namespace graph
