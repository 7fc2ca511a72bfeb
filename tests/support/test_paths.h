// Where the tests find the project's examples and test data (set by CMake).
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace testing_support {

inline std::filesystem::path sourceDir() { return SHADEGRAPH_SOURCE_DIR; }
inline std::filesystem::path examplesDir() { return sourceDir() / "examples"; }

// Every examples/*.json, sorted: adding an example adds its tests.
inline std::vector<std::string> exampleFiles() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(examplesDir()))
        if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

// A test-name-safe form of a file name.
inline std::string testName(const std::string& file) {
    std::string out;
    for (char c : file.substr(0, file.rfind('.'))) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return out;
}

}  // namespace testing_support
