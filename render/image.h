// A rendered image: linear-light float RGBA, row 0 at the top.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  // width * height * 4 floats, rows top to bottom, linear light

    std::array<float, 4> at(int x, int y) const {
        const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x)) * 4;
        return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
    }
};

}  // namespace render
