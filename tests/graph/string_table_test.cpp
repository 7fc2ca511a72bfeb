// StringTable: numbering in insertion order, lookups, growth past any reservation.
#include <gtest/gtest.h>

#include <string>

#include "graph/string_table.h"

namespace {

using graph::StringTable;

TEST(StringTable, NumbersStringsInTheOrderAdded) {
    StringTable t;
    bool added = false;
    EXPECT_EQ(t.insert("b", &added), 0u);
    EXPECT_TRUE(added);
    EXPECT_EQ(t.insert("a", &added), 1u);
    EXPECT_TRUE(added);
    EXPECT_EQ(t.insert("b", &added), 0u);
    EXPECT_FALSE(added);
    EXPECT_EQ(t.insert(""), 2u);
    EXPECT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0], "b");
    EXPECT_EQ(t[1], "a");
    EXPECT_EQ(t[2], "");
    EXPECT_EQ(t.find("a"), 1u);
    EXPECT_EQ(t.find(""), 2u);
    EXPECT_EQ(t.find("c"), StringTable::npos);
    EXPECT_EQ(StringTable().find("a"), StringTable::npos);
}

TEST(StringTable, GrowsPastItsReservation) {
    StringTable t;
    t.reserve(4, 8);
    const int count = 50000;
    for (int i = 0; i < count; ++i) ASSERT_EQ(t.insert("n" + std::to_string(i)), static_cast<size_t>(i));
    for (int i = 0; i < count; ++i) {
        bool added = true;
        ASSERT_EQ(t.insert("n" + std::to_string(i), &added), static_cast<size_t>(i));
        ASSERT_FALSE(added);
        ASSERT_EQ(t[static_cast<size_t>(i)], "n" + std::to_string(i));
    }
    EXPECT_EQ(t.find("n" + std::to_string(count)), StringTable::npos);
}

TEST(StringTable, TellsApartStringsOfEqualHashSlots) {
    // A tiny table: every string collides with others in the slot array.
    StringTable t;
    for (const char* s : {"x", "xx", "xxx", "x_2", "x_3", "y"}) t.insert(s);
    EXPECT_EQ(t.find("xx"), 1u);
    EXPECT_EQ(t.find("x_3"), 4u);
    EXPECT_EQ(t.find("x_4"), StringTable::npos);
}

}  // namespace
