// Text: growing its buffer.
#include "codegen/text.h"

#include <algorithm>

namespace codegen {

void Text::reserve(size_t capacity) {
    if (capacity <= m_capacity) return;
    std::unique_ptr<char[]> data(new char[capacity]);  // uninitialised: untouched capacity costs no page
    if (m_size > 0) std::memcpy(data.get(), m_data.get(), m_size);
    m_data = std::move(data);
    m_capacity = capacity;
}

void Text::grow(size_t more) { reserve(std::max(2 * m_capacity, m_size + more + 64)); }

}  // namespace codegen
