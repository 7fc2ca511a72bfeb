// Saving a file so that no failure loses it: a temporary beside the real target, flushed, then
// renamed over it; symbolic links written through, the file's mode kept, read-only files refused.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace graph {

struct AtomicWriteOptions {
    // A file without any write permission is replaced only when the user said so.
    bool replaceReadOnly = false;
};

// Writes `text` to `path` atomically. When `path` is a symbolic link, its final target is written
// (the link stays a link); an existing file keeps its permission bits. Temporaries that killed
// writers left beside the target (`<name>.tmp-<pid>` of a process that no longer runs) are
// removed. Returns false and sets `error` (naming the file and the reason) on failure, leaving
// the old file as it was and no temporary behind.
bool writeFileAtomically(const std::filesystem::path& path, std::string_view text, std::string* error,
                         const AtomicWriteOptions& options = {});

// Where a write to `path` lands: `path` with every symbolic link followed (also a dangling one).
std::filesystem::path writeTarget(const std::filesystem::path& path);

// True when `path` (followed through links) exists and has no write permission for anyone, the
// case in which writeFileAtomically asks for replaceReadOnly. Mode bits, not access(2), so that
// root is asked too.
bool isReadOnlyFile(const std::filesystem::path& path);

// Removes the temporaries of `target` (`<name>.tmp-<pid>`) whose process no longer runs.
void removeStaleTemporaries(const std::filesystem::path& target);

}  // namespace graph
