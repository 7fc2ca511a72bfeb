// Unsaved work outlives a crash: the graph is kept serialized in memory while the document has
// unsaved changes, and a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) or an uncaught
// exception writes that text to the recovery file before the process dies, with only
// async-signal-safe calls. The next start finds the file and offers it (recovery.h).
#pragma once

#include <filesystem>

#include "editor/document.h"

namespace editor {

// Installs the handlers (once per process) writing to `recoveryFile` (and its ".path" beside it,
// as Recovery does). Call again to change the file.
void installCrashRecovery(const std::filesystem::path& recoveryFile);

// Keeps `document`'s text ready for the handlers: serialized again when its revision changed, at
// most every `minInterval` seconds of `now` (a 10,000-node graph takes milliseconds). A clean
// document leaves nothing to write.
void prepareCrashRecovery(const Document& document, double now, double minInterval = 0.5);

// Forgets the prepared text (after a save or a clean exit).
void clearCrashRecovery();

}  // namespace editor
