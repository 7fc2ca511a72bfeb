// What the property tests share: how many graphs from which seed (environment), a rerun hint
// and a copy of a failing graph on disk, and GLSL with its // comments removed.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "graph/graph.h"
#include "graph/json_io.h"

namespace proptest {

// SHADEGRAPH_PROPERTY_COUNT graphs (default `fallback`), seeds SHADEGRAPH_PROPERTY_SEED (default 1) on.
inline int propertyCount(int fallback = 20) {
    const char* v = std::getenv("SHADEGRAPH_PROPERTY_COUNT");
    return v && std::atoi(v) > 0 ? std::atoi(v) : fallback;
}
inline uint64_t firstSeed() {
    const char* v = std::getenv("SHADEGRAPH_PROPERTY_SEED");
    return v ? std::strtoull(v, nullptr, 10) : 1;
}

// How to run the test for one graph alone.
inline std::string rerunHint(uint64_t seed) {
    return "seed " + std::to_string(seed) + "; rerun it alone with SHADEGRAPH_PROPERTY_SEED=" + std::to_string(seed) +
           " SHADEGRAPH_PROPERTY_COUNT=1";
}

// Saves the graph to the temp folder, and says where, if the test fails while this is alive.
class KeepOnFailure {
public:
    KeepOnFailure(const char* test, uint64_t seed, const graph::Graph& g)
        : m_test(test), m_seed(seed), m_graph(g), m_parts(parts()) {}
    ~KeepOnFailure() {
        const auto* result = ::testing::UnitTest::GetInstance()->current_test_info()->result();
        bool failed = false;
        for (int k = m_parts; k < result->total_part_count(); ++k)
            failed = failed || result->GetTestPartResult(k).failed();
        if (!failed) return;
        const auto file =
            std::filesystem::temp_directory_path() / ("shadegraph_" + m_test + "_" + std::to_string(m_seed) + ".json");
        std::string error;
        if (graph::saveGraphFile(m_graph, file, &error))
            std::cerr << "the failing graph is in " << file.string() << "\n";
    }
    KeepOnFailure(const KeepOnFailure&) = delete;
    KeepOnFailure& operator=(const KeepOnFailure&) = delete;

private:
    static int parts() { return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count(); }
    std::string m_test;
    uint64_t m_seed;
    const graph::Graph& m_graph;
    int m_parts;
};

// The source with every // comment cut off its line.
inline std::string withoutLineComments(const std::string& source) {
    std::string out;
    size_t start = 0;
    while (start < source.size()) {
        size_t end = source.find('\n', start);
        if (end == std::string::npos) end = source.size();
        const std::string line = source.substr(start, end - start);
        out += line.substr(0, line.find("//")) + "\n";
        start = end + 1;
    }
    return out;
}

}  // namespace proptest
