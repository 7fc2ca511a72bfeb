// One fuzz input through the whole front end (JSON load, save-load, validate, codegen, glslang),
// with the properties that must hold for any bytes. Shared by the libFuzzer target and the
// regression test over tests/data/fuzz_regressions/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "graph/diagnostic.h"

namespace fuzzing {

struct Outcome {
    std::vector<graph::Diagnostic> diagnostics;  // of the first stage that refused the input
    bool loaded = false;                         // parseGraph accepted it
    bool generated = false;                      // codegen produced a program
    bool checkedWithGlslang = false;
    // Broken properties: each is a bug (the fuzzer aborts on the first, the regression test fails).
    std::vector<std::string> violations;
};

enum class Glslang { Never, Sometimes, Always };

// Relative file names resolve against examples/, so the seed corpus's textures exist.
// `Sometimes` runs glslang on one generated program in eight (by a hash of the input: reproducible).
Outcome runPipeline(std::string_view bytes, Glslang glslang);

}  // namespace fuzzing
