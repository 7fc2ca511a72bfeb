// The batch manifest (manifest.jsonl beside the images): one JSON line per finished image with its
// graph, the graph's content hash, the overrides and timings. Each line is appended with one
// write, after its image is in place, so a killed batch leaves a valid record of what exists.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graph/variations.h"

namespace cli {

class Manifest {
public:
    Manifest() = default;
    ~Manifest();
    Manifest(const Manifest&) = delete;
    Manifest& operator=(const Manifest&) = delete;

    // Opens `path` for appending (created if missing); false and *error if it cannot be.
    bool open(const std::filesystem::path& path, std::string* error);
    bool isOpen() const { return m_fd >= 0; }
    // Appends `line` and a newline in one write; false and *error if the disk refuses.
    bool add(const nlohmann::ordered_json& line, std::string* error);

private:
    int m_fd = -1;
};

// Where a batch's manifest goes: `folder`/manifest.jsonl, or manifest.shard-I-of-N.jsonl for one
// shard of a batch, so that shards on other hosts never write one file (`cat` merges them).
std::filesystem::path manifestPath(const std::filesystem::path& folder, size_t shardIndex, size_t shardCount);

// "fnv1a64:<16 hex digits>" of `bytes`: names a graph file's content, to trace an image to it.
std::string contentHash(const std::string& bytes);
// contentHash of the file at `path` as it is now ("" if it cannot be read).
std::string fileHash(const std::string& path);

// How long one image's phases took, in seconds.
struct Timings {
    double prepare = 0.0;  // load, overrides, validation, code generation
    double draw = 0.0;     // compile (when the program is new), draw and readback
    double encode = 0.0;   // compression and the atomic write
};
// Seconds from `start` until now, for Timings.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
// Adds "seconds" (the whole) and "timings" (each phase), to the millisecond, to a manifest line.
void addTimings(nlohmann::ordered_json& line, const Timings& timings);

// The manifest's "set" object of --set texts (node.input=value), value as given.
nlohmann::ordered_json overrideValues(const std::vector<std::string>& texts);
// The manifest's "values" object: each sampled input's number or array of numbers.
nlohmann::ordered_json sampledValues(const std::vector<graph::SampledValue>& sampled);

}  // namespace cli
