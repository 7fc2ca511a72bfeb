// The crash handlers and the two text slots they read: the UI thread fills the slot not in use,
// then flips an atomic index, so a handler (on any thread, at any moment) reads a whole text.
#include "editor/crash_recovery.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <exception>
#include <string>

#include "graph/json_io.h"

namespace editor {

namespace {

struct Slot {
    std::string graph;
    std::string originalPath;
    bool dirty = false;
};

Slot g_slots[2];
std::atomic<int> g_current{0};
std::atomic<bool> g_writing{false};
std::string g_file, g_fileTmp, g_pathFile, g_pathFileTmp;  // set before the handlers are
unsigned long long g_preparedRevision = ~0ull;
double g_preparedAt = -1e9;

const int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// Only async-signal-safe calls from here on: open, write, fsync, close, rename.
void writeWhole(const std::string& target, const std::string& tmp, const std::string& text) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return;
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    const bool complete = done == text.size() && ::fsync(fd) == 0;
    ::close(fd);
    if (complete)
        ::rename(tmp.c_str(), target.c_str());
    else
        ::unlink(tmp.c_str());
}

void writeRecovery() {
    // The first fatal event writes; a second one (a crash while writing) must not.
    if (g_writing.exchange(true)) return;
    const Slot& slot = g_slots[g_current.load()];
    if (!slot.dirty || g_file.empty()) return;
    writeWhole(g_pathFile, g_pathFileTmp, slot.originalPath);
    writeWhole(g_file, g_fileTmp, slot.graph);
}

void onFatalSignal(int signal) {
    writeRecovery();
    // Die of the same signal, as without us (the default action, core dump included).
    std::signal(signal, SIG_DFL);
    ::raise(signal);
}

void onTerminate() {
    writeRecovery();
    std::signal(SIGABRT, SIG_DFL);
    std::abort();
}

}  // namespace

void installCrashRecovery(const std::filesystem::path& recoveryFile) {
    std::error_code ec;
    std::filesystem::create_directories(recoveryFile.parent_path(), ec);
    g_file = recoveryFile.string();
    g_fileTmp = g_file + ".tmp-crash";
    g_pathFile = g_file + ".path";
    g_pathFileTmp = g_pathFile + ".tmp-crash";
    static bool installed = false;
    if (installed) return;
    installed = true;
    for (int signal : kSignals) {
        struct sigaction action {};
        action.sa_handler = onFatalSignal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND | SA_NODEFER;
        sigaction(signal, &action, nullptr);
    }
    std::set_terminate(onTerminate);
}

void prepareCrashRecovery(const Document& document, double now, double minInterval) {
    const bool dirty = document.dirty();
    if (!dirty) {
        if (g_slots[g_current.load()].dirty) clearCrashRecovery();
        return;
    }
    if (document.revision() == g_preparedRevision || now - g_preparedAt < minInterval) return;
    g_preparedRevision = document.revision();
    g_preparedAt = now;
    const int next = 1 - g_current.load();
    Slot& slot = g_slots[next];
    slot.graph = graph::serializeGraph(document.graph());
    slot.originalPath = document.path().string();
    slot.dirty = true;
    g_current.store(next);
}

void clearCrashRecovery() {
    const int next = 1 - g_current.load();
    g_slots[next].dirty = false;
    g_current.store(next);
    g_preparedRevision = ~0ull;
}

}  // namespace editor
