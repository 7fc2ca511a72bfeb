// The generated GLSL: both stages, read-only, with copy to clipboard and export to a file.
#pragma once

#include <string>

#include "codegen/program.h"

namespace editor {

class CodePanel {
public:
    // `program` is what the generator produced (null when the graph does not generate).
    // Returns true when the user asked to export the fragment shader.
    bool draw(const codegen::Program* program);

private:
    int m_stage = 1;  // 0 vertex, 1 fragment
};

}  // namespace editor
