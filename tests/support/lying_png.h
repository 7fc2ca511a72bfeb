// A small PNG file whose header claims any size: the signature, an IHDR chunk with the claimed
// width and height, a short IDAT and IEND, every chunk with its right CRC, so that readers take
// the header at its word (what a hostile or broken file does).
#pragma once

#include <cstdint>
#include <string>

namespace testing_support {

inline uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

inline std::string bigEndian(uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

inline std::string pngChunk(const std::string& type, const std::string& data) {
    return bigEndian(static_cast<uint32_t>(data.size())) + type + data + bigEndian(crc32(type + data));
}

// 8-bit RGBA, claiming width x height, with a few bytes of (not decodable to the end) image data.
inline std::string pngClaiming(uint32_t width, uint32_t height) {
    const std::string header = bigEndian(width) + bigEndian(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", header) +
           pngChunk("IDAT", std::string("\x78\x9c\x63\x60\x00\x00\x00\x02\x00\x01", 10)) + pngChunk("IEND", "");
}

}  // namespace testing_support
