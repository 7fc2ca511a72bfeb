// Parameter sweeps (render --sweep sweep.json): lists or ranges of values per input, combined as a
// grid (every combination) or zipped (the i-th value of each), each point a set of overrides.
//
//   {"mode": "grid",
//    "inputs": {"n.scale": [10, 20, 40],
//               "shade.kd": [[1, 0, 0], [0, 1, 0]],
//               "bump.strength": {"from": 0, "to": 0.05, "steps": 6}}}
#pragma once

#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/overrides.h"

namespace graph {

// More points than this is surely a mistake (a grid's size is the product of its lists).
constexpr size_t kMaxSweepPoints = 1000000;

struct Sweep {
    std::vector<std::vector<Override>> points;  // each point's overrides, in the file's input order
};

// Parses a sweep file's text; problems name `file` and the JSON path. A grid varies its last
// input fastest. Values are numbers or arrays of 2 to 4 numbers (checked against each graph's
// types when applied, like --set), or a string for a setting.
Sweep parseSweep(const std::string& text, const std::string& file, std::vector<Diagnostic>& diagnostics);

}  // namespace graph
