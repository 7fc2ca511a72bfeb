// The four value types of a port and the implicit coercions between them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace graph {

// A port's value type; the number is the component count.
enum class ValueType { Float = 1, Vec2 = 2, Vec3 = 3, Vec4 = 4 };

inline int componentCount(ValueType t) { return static_cast<int>(t); }
std::string_view typeName(ValueType t);                      // "float", "vec2", ...
std::optional<ValueType> parseTypeName(std::string_view s);  // the inverse
std::optional<ValueType> typeWithComponents(int n);          // 1..4

// Implicit coercion rules (a link from `from` into an input of type `to`):
//   same type                 identity
//   float -> vec2/vec3/vec4   broadcast:  vec3(x)
//   vecN  -> shorter vecM     truncate:   v.xy, v.xyz
//   vec2  -> vec3 / vec4      extend:     vec3(v, 0.0), vec4(v, 0.0, 1.0)
//   vec3  -> vec4             extend:     vec4(v, 1.0)  (a colour becomes opaque)
//   vecN  -> float            an error: which component is meant is ambiguous (use `split`)
bool canCoerce(ValueType from, ValueType to);

// The GLSL expression converting `expr` of type `from` to `to`; requires canCoerce(from, to).
std::string coerceExpression(const std::string& expr, ValueType from, ValueType to);

// The same conversion as the text around the expression: prefix + expr + suffix. For code that
// writes into one buffer (the code generator) without building a string per expression.
struct Coercion {
    std::string_view prefix, suffix;
};
Coercion coercion(ValueType from, ValueType to);

}  // namespace graph
