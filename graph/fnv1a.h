// FNV-1a, 64 bits: a fast hash of bytes that is the same on every machine and run (not
// cryptographic), for cache keys, manifests and reproducible random streams.
#pragma once

#include <string_view>

namespace graph {

class Fnv1a {
public:
    Fnv1a& add(std::string_view bytes) {
        for (unsigned char c : bytes) {
            m_hash ^= c;
            m_hash *= 1099511628211ull;
        }
        return *this;
    }
    // A number's bytes in this machine's order: for in-memory keys, not for files.
    template <typename Number>
    Fnv1a& addBytesOf(Number x) {
        return add(std::string_view(reinterpret_cast<const char*>(&x), sizeof x));
    }
    unsigned long long value() const { return m_hash; }

private:
    unsigned long long m_hash = 14695981039346656037ull;
};

inline unsigned long long fnv1a(std::string_view bytes) { return Fnv1a().add(bytes).value(); }

}  // namespace graph
