// The implicit coercion rules: which links convert, how, and which are errors.
#include <gtest/gtest.h>

#include "graph/value_type.h"

namespace {

using graph::ValueType;

TEST(ValueType, CoercionTable) {
    const ValueType all[] = {ValueType::Float, ValueType::Vec2, ValueType::Vec3, ValueType::Vec4};
    for (ValueType from : all)
        for (ValueType to : all) {
            const bool expected = from == to || from == ValueType::Float || to != ValueType::Float;
            EXPECT_EQ(graph::canCoerce(from, to), expected) << typeName(from) << " -> " << typeName(to);
        }
}

TEST(ValueType, CoercionExpressions) {
    using graph::coerceExpression;
    EXPECT_EQ(coerceExpression("x", ValueType::Vec3, ValueType::Vec3), "x");
    EXPECT_EQ(coerceExpression("x", ValueType::Float, ValueType::Vec3), "vec3(x)");
    EXPECT_EQ(coerceExpression("x", ValueType::Vec4, ValueType::Vec3), "(x).xyz");
    EXPECT_EQ(coerceExpression("x", ValueType::Vec3, ValueType::Vec2), "(x).xy");
    EXPECT_EQ(coerceExpression("x", ValueType::Vec2, ValueType::Vec3), "vec3(x, 0.0)");
    EXPECT_EQ(coerceExpression("x", ValueType::Vec2, ValueType::Vec4), "vec4(x, 0.0, 1.0)");
    EXPECT_EQ(coerceExpression("x", ValueType::Vec3, ValueType::Vec4), "vec4(x, 1.0)");
}

TEST(ValueType, Names) {
    for (int n = 1; n <= 4; ++n) {
        auto t = graph::typeWithComponents(n);
        ASSERT_TRUE(t);
        EXPECT_EQ(graph::parseTypeName(graph::typeName(*t)), t);
    }
    EXPECT_FALSE(graph::parseTypeName("vec5"));
    EXPECT_FALSE(graph::typeWithComponents(0));
}

}  // namespace
