// The batch manifest: append-only JSON lines, one write each.
#include "cli/manifest.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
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

}  // namespace cli
