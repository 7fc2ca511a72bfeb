// libFuzzer target: any bytes through JSON load, save-load, validate, codegen and (sometimes) glslang.
// Built by scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined); see docs/robustness.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const fuzzing::Glslang glslang =
        std::getenv("SHADEGRAPH_FUZZ_GLSLANG_ALWAYS") ? fuzzing::Glslang::Always : fuzzing::Glslang::Sometimes;
    const fuzzing::Outcome out = fuzzing::runPipeline({reinterpret_cast<const char*>(data), size}, glslang);
    if (!out.violations.empty()) {
        std::fprintf(stderr, "shadegraph fuzz: property broken: %s\n", out.violations.front().c_str());
        std::abort();
    }
    if (!out.loaded && out.diagnostics.empty()) {
        std::fprintf(stderr, "shadegraph fuzz: input refused without a diagnostic\n");
        std::abort();
    }
    return 0;
}
