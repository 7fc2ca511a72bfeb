// Atomic file replacement through links, keeping modes, cleaning up after killed writers.
#include "graph/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace graph {

namespace {

constexpr const char* kTemporaryInfix = ".tmp-";

std::string temporaryName(const std::filesystem::path& target, long pid) {
    return target.filename().string() + kTemporaryInfix + std::to_string(pid);
}

bool processRuns(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

std::string reason() { return std::strerror(errno); }

}  // namespace

std::filesystem::path writeTarget(const std::filesystem::path& path) {
    std::filesystem::path current = path;
    // A chain longer than the kernel's own limit (40) is a loop; write the link itself then.
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!std::filesystem::is_symlink(std::filesystem::symlink_status(current, ec))) return current;
        const std::filesystem::path next = std::filesystem::read_symlink(current, ec);
        if (ec) return current;
        current = next.is_absolute() ? next : current.parent_path() / next;
    }
    return path;
}

bool isReadOnlyFile(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(writeTarget(path).c_str(), &st) != 0) return false;
    return S_ISREG(st.st_mode) && (st.st_mode & 0222) == 0;
}

void removeStaleTemporaries(const std::filesystem::path& target) {
    const std::string prefix = target.filename().string() + kTemporaryInfix;
    std::error_code ec;
    const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const long pid = std::stol(digits);
        if (pid == ::getpid() || processRuns(pid)) continue;
        std::error_code ignored;
        std::filesystem::remove(it->path(), ignored);
    }
}

bool writeFileAtomically(const std::filesystem::path& path, std::string_view text, std::string* error,
                         const AtomicWriteOptions& options) {
    const std::filesystem::path target = writeTarget(path);
    const std::filesystem::path tmp = target.parent_path() / temporaryName(target, ::getpid());
    auto fail = [&](const std::string& what) {
        if (error) *error = what + ": " + path.string();
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return false;
    };
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    if (exists && !S_ISREG(existing.st_mode)) return fail("not a regular file, not replaced");
    if (exists && (existing.st_mode & 0222) == 0 && !options.replaceReadOnly)
        return fail("the file is read-only, not replaced (make it writable, or confirm the replacement)");
    removeStaleTemporaries(target);

    // 0666 less the umask, as for any new file; an existing file's own bits below.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) return fail("cannot create a file (" + reason() + ") beside");
    if (exists && ::fchmod(fd, existing.st_mode & 07777) != 0) {
        const std::string why = reason();
        ::close(fd);
        return fail("cannot keep the file's mode (" + why + ")");
    }
    size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = n < 0 ? reason() : "nothing written";
            ::close(fd);
            return fail("cannot write (" + why + ")");
        }
        written += static_cast<size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const std::string why = reason();
        ::close(fd);
        return fail("cannot flush (" + why + ")");
    }
    if (::close(fd) != 0) return fail("cannot flush (" + reason() + ")");
    if (::rename(tmp.c_str(), target.c_str()) != 0) return fail("cannot replace (" + reason() + ")");
    // The rename itself is durable once the folder is flushed.
    const int dir =
        ::open(target.parent_path().empty() ? "." : target.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return true;
}

}  // namespace graph
