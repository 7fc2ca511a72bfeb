// Append-only text with inline appends, for the code generator's output buffers.
#pragma once

#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace codegen {

// std::string's appends are calls into the library; code generation makes some 30 of them per
// node. Here the common case (the text fits) is inline and growing is a call.
class Text {
public:
    Text& operator+=(std::string_view s) {
        if (s.size() > m_capacity - m_size) grow(s.size());
        if (!s.empty()) std::memcpy(m_data.get() + m_size, s.data(), s.size());
        m_size += s.size();
        return *this;
    }
    Text& operator+=(char c) {
        if (m_size == m_capacity) grow(1);
        m_data[m_size++] = c;
        return *this;
    }
    void reserve(size_t capacity);
    void clear() { m_size = 0; }
    size_t size() const { return m_size; }
    std::string_view view() const { return {m_data.get(), m_size}; }
    std::string str() const { return std::string(view()); }

private:
    void grow(size_t more);  // out of line: keeps the appends small enough to inline

    std::unique_ptr<char[]> m_data;
    size_t m_size = 0;
    size_t m_capacity = 0;
};

}  // namespace codegen
