// The live evaluator's picture against the compiled program's, both at one sample per pixel,
// compared where the two are meant to agree (see evaluator_test.cpp).
#pragma once

#include <string>
#include <vector>

#include "graph/graph.h"
#include "render/evaluator.h"

namespace rendertest {

struct Parity {
    std::string fallback;  // why the graph is the compiled program's alone ("" if evaluated)
    int passes = 0;
    int compared = 0;   // pixels whose 3x3 neighbourhood is covered and continuous
    int differing = 0;  // of those, pixels off by more than kSameRounding in a channel
    double worst = 0.0, mean = 0.0;
};

// Float rounding of differently optimised code: well under an 8-bit step (as the golden tests).
constexpr double kSameRounding = 1.0 / 512.0;

// The process's evaluator, on rendertest::renderer().
render::Evaluator& evaluator();

// Per pixel of the evaluator's last draw (row 0 at the top): its 3x3 neighbourhood is covered and
// continuous in texture coordinate and position, so that the two paths are meant to agree there.
std::vector<bool> comparablePixels(render::Evaluator& evaluator);

// Renders `graph` both ways at size x size; fails the test on any error. The evaluator draws the
// passes' programs as it finds them (the generic program where a pass's own is not built), then,
// with `ownPrograms`, again with every pass's own program built; the figures are the worse.
Parity evaluatorParity(const graph::Graph& graph, int size, bool ownPrograms = true);

// The graph has a node that takes screen-space derivatives of a value (antialiased checker and
// stripes, texture lookups' level of detail), where the two may differ by design.
bool takesDerivatives(const graph::Graph& graph);

}  // namespace rendertest
