// The editor regenerates the shader on every edit: a 10,000-node graph allocates and frees a few
// MB each time. glibc hands large freed blocks back to the kernel (mmap'd blocks at once, the heap's
// top past 128 KB), so the next regeneration page-faults them in again: 12 of 15.6 ms per codegen
// of a 10,000-node chain on this machine (tests/bench/codegen_bench, docs/performance.md).
// Keeping up to 256 MB of freed memory in the process avoids that.
#pragma once

#include <malloc.h>

namespace editor {

inline void retainFreedMemory() {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace editor
