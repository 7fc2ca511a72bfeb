// Value type names and the implicit coercion rules documented in value_type.h.
#include "graph/value_type.h"

#include <cassert>

namespace graph {

std::string_view typeName(ValueType t) {
    switch (t) {
        case ValueType::Float: return "float";
        case ValueType::Vec2: return "vec2";
        case ValueType::Vec3: return "vec3";
        case ValueType::Vec4: return "vec4";
    }
    return "float";
}

std::optional<ValueType> parseTypeName(std::string_view s) {
    for (ValueType t : {ValueType::Float, ValueType::Vec2, ValueType::Vec3, ValueType::Vec4})
        if (typeName(t) == s) return t;
    return std::nullopt;
}

std::optional<ValueType> typeWithComponents(int n) {
    if (n < 1 || n > 4) return std::nullopt;
    return static_cast<ValueType>(n);
}

bool canCoerce(ValueType from, ValueType to) {
    return from == to || from == ValueType::Float || to != ValueType::Float;
}

Coercion coercion(ValueType from, ValueType to) {
    assert(canCoerce(from, to) && "check canCoerce() before asking for a coercion");
    if (from == to) return {"", ""};
    if (from == ValueType::Float) {
        static constexpr std::string_view broadcast[] = {"", "", "vec2(", "vec3(", "vec4("};
        return {broadcast[componentCount(to)], ")"};
    }
    if (componentCount(to) < componentCount(from)) {
        static constexpr std::string_view truncate[] = {"", ").x", ").xy", ").xyz"};
        return {"(", truncate[componentCount(to)]};
    }
    if (from == ValueType::Vec2 && to == ValueType::Vec3) return {"vec3(", ", 0.0)"};
    if (from == ValueType::Vec2 && to == ValueType::Vec4) return {"vec4(", ", 0.0, 1.0)"};
    return {"vec4(", ", 1.0)"};  // vec3 -> vec4
}

std::string coerceExpression(const std::string& expr, ValueType from, ValueType to) {
    const Coercion c = coercion(from, to);
    std::string out;
    out.reserve(c.prefix.size() + expr.size() + c.suffix.size());
    return out.append(c.prefix).append(expr).append(c.suffix);
}

}  // namespace graph
