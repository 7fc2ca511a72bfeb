// Questions about a generated program.
#include "codegen/program.h"

#include <string_view>

namespace codegen {

namespace {

bool identifierChar(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

}  // namespace

bool readsTime(std::string_view source) {
    constexpr std::string_view name = "u_time";
    constexpr std::string_view declaration = "uniform float ";
    for (size_t at = source.find(name); at != std::string_view::npos; at = source.find(name, at + name.size())) {
        const size_t end = at + name.size();
        if (at > 0 && identifierChar(source[at - 1])) continue;
        if (end < source.size() && identifierChar(source[end])) continue;
        if (at >= declaration.size() && source.substr(at - declaration.size(), declaration.size()) == declaration) continue;
        return true;
    }
    return false;
}

bool usesTime(const Program& program) { return readsTime(program.fragmentSource) || readsTime(program.vertexSource); }

}  // namespace codegen
