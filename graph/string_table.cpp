// StringTable: open addressing over flat arrays.
#include "graph/string_table.h"

#include <cassert>

namespace graph {

// FNV-1a: the strings are short (ids, GLSL names), and it inlines where std::hash is a call. The
// slots take the low bits; folding the high half in lets every bit of the product count there.
static size_t hashOf(std::string_view s) {
    uint64_t h = 14695981039346656037ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 32));
}

// The slot array is kept at most three quarters full.
static bool crowded(size_t strings, size_t slots) { return 4 * strings > 3 * slots; }

void StringTable::reserve(size_t strings, size_t characters) {
    m_chars.reserve(characters);
    m_ends.reserve(strings);
    m_hashes.reserve(strings);
    if (crowded(strings, m_slots.size())) rehash(4 * strings / 3 + 1);
}

size_t StringTable::insert(std::string_view s, bool* added) {
    if (crowded(size() + 1, m_slots.size())) rehash(2 * m_slots.size());
    const size_t hash = hashOf(s);
    uint32_t& slot = m_slots[slotOf(s, hash)];
    if (added) *added = slot == 0;
    if (slot != 0) return slot - 1;
    assert(size() < UINT32_MAX && "StringTable numbers strings with 32 bits");
    m_chars.append(s);
    m_ends.push_back(m_chars.size());
    m_hashes.push_back(hash);
    slot = static_cast<uint32_t>(size());
    return size() - 1;
}

size_t StringTable::find(std::string_view s) const {
    if (m_slots.empty()) return npos;
    const uint32_t slot = m_slots[slotOf(s, hashOf(s))];
    return slot == 0 ? npos : slot - 1;
}

std::string_view StringTable::operator[](size_t number) const {
    const size_t begin = number == 0 ? 0 : m_ends[number - 1];
    return std::string_view(m_chars).substr(begin, m_ends[number] - begin);
}

size_t StringTable::slotOf(std::string_view s, size_t hash) const {
    const size_t mask = m_slots.size() - 1;
    size_t i = hash & mask;
    for (; m_slots[i] != 0; i = (i + 1) & mask) {
        const size_t k = m_slots[i] - 1;
        if (m_hashes[k] == hash && (*this)[k] == s) break;
    }
    return i;
}

void StringTable::rehash(size_t atLeast) {
    size_t slots = 16;
    while (slots < atLeast) slots *= 2;
    m_slots.assign(slots, 0);
    for (size_t k = 0; k < size(); ++k) {
        size_t i = m_hashes[k] & (slots - 1);
        while (m_slots[i] != 0) i = (i + 1) & (slots - 1);
        m_slots[i] = static_cast<uint32_t>(k + 1);
    }
}

}  // namespace graph
