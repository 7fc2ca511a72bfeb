// A set of strings numbered in the order they were added, in one character buffer and flat arrays.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace graph {

// For the tens of thousands of short strings of a large graph (node ids, generated GLSL names),
// where a node-based hash set spends most of its time allocating and freeing a node per string.
// Open addressing with linear probing over one array of slots.
class StringTable {
public:
    static constexpr size_t npos = static_cast<size_t>(-1);

    // Room for `strings` strings of `characters` characters in all, without growing.
    void reserve(size_t strings, size_t characters = 0);
    // Adds `s` unless it is there; its number either way. `added` (if given) tells which.
    // `s` must not view this table's own text (operator[]): adding may move it.
    size_t insert(std::string_view s, bool* added = nullptr);
    // The number of `s`, or npos.
    size_t find(std::string_view s) const;
    std::string_view operator[](size_t number) const;
    size_t size() const { return m_ends.size(); }

private:
    // The slot holding `s`, or the free slot where it would go.
    size_t slotOf(std::string_view s, size_t hash) const;
    void rehash(size_t slots);

    std::string m_chars;           // the strings back to back
    std::vector<size_t> m_ends;    // per string: where it ends in m_chars
    std::vector<size_t> m_hashes;  // per string: its hash, so that growing rehashes no text
    std::vector<uint32_t> m_slots; // 0: free, else 1 + a string's number; a power of two long
};

}  // namespace graph
