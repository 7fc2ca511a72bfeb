// The batch manifest: append-only JSON lines, one write each.
#include "cli/manifest.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "graph/fnv1a.h"

namespace cli {

Manifest::~Manifest() {
    if (m_fd >= 0) ::close(m_fd);
}

bool Manifest::open(const std::filesystem::path& path, std::string* error) {
    m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (m_fd < 0) *error = "cannot open manifest " + path.string() + ": " + std::strerror(errno);
    return m_fd >= 0;
}

bool Manifest::add(const nlohmann::ordered_json& line, std::string* error) {
    const std::string text = line.dump() + "\n";
    const ssize_t written = ::write(m_fd, text.data(), text.size());
    if (written == static_cast<ssize_t>(text.size())) return true;
    *error = std::string("cannot write the manifest: ") + (written < 0 ? std::strerror(errno) : "the disk took part of a line");
    return false;
}

std::filesystem::path manifestPath(const std::filesystem::path& folder, size_t shardIndex, size_t shardCount) {
    if (shardCount <= 1) return folder / "manifest.jsonl";
    return folder / ("manifest.shard-" + std::to_string(shardIndex) + "-of-" + std::to_string(shardCount) + ".jsonl");
}

std::string contentHash(const std::string& bytes) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", graph::fnv1a(bytes));
    return std::string("fnv1a64:") + hex;
}

std::string fileHash(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::stringstream bytes;
    bytes << in.rdbuf();
    return contentHash(bytes.str());
}

void addTimings(nlohmann::ordered_json& line, const Timings& timings) {
    const auto rounded = [](double seconds) { return std::round(seconds * 1000.0) / 1000.0; };
    line["seconds"] = rounded(timings.prepare + timings.draw + timings.encode);
    line["timings"] = {{"prepare", rounded(timings.prepare)}, {"draw", rounded(timings.draw)}, {"encode", rounded(timings.encode)}};
}

nlohmann::ordered_json overrideValues(const std::vector<std::string>& texts) {
    nlohmann::ordered_json set = nlohmann::ordered_json::object();
    for (const std::string& text : texts) {
        const size_t equals = text.find('=');
        set[text.substr(0, equals)] = equals == std::string::npos ? "" : text.substr(equals + 1);
    }
    return set;
}

nlohmann::ordered_json sampledValues(const std::vector<graph::SampledValue>& sampled) {
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const graph::SampledValue& v : sampled) {
        nlohmann::ordered_json value;
        if (v.value.size == 1) value = v.value.v[0];
        else
            for (int c = 0; c < v.value.size; ++c) value.push_back(v.value.v[static_cast<size_t>(c)]);
        values[v.node + "." + v.input] = value;
    }
    return values;
}

}  // namespace cli
