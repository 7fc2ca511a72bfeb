// Normal map baking with OpenImageIO.
#include "render/normal_bake.h"

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace render {

std::vector<float> bakeNormalMap(const HeightField& field, double strength, double extent) {
    const int w = field.width, h = field.height;
    std::vector<float> out(static_cast<size_t>(w) * h * 3);
    auto at = [&](int x, int y) {
        x = (x % w + w) % w;
        y = (y % h + h) % h;
        return static_cast<double>(field.values[static_cast<size_t>(y) * w + x]);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Texels are 1/w apart in s and 1/h in t; t grows upwards, rows downwards.
            const double b_s = strength * (at(x + 1, y) - at(x - 1, y)) * w / 2.0;
            const double b_t = strength * (at(x, y - 1) - at(x, y + 1)) * h / 2.0;
            double nx = -b_s / extent, ny = -b_t / extent, nz = 1.0;
            const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
            float* p = &out[(static_cast<size_t>(y) * w + x) * 3];
            p[0] = static_cast<float>((nx / len + 1.0) / 2.0);
            p[1] = static_cast<float>((ny / len + 1.0) / 2.0);
            p[2] = static_cast<float>((nz / len + 1.0) / 2.0);
        }
    return out;
}

bool bakeNormalMapFile(const std::string& heightPath, const std::string& normalPath, double strength, double extent,
                       std::string* error) {
    OIIO::ImageBuf input(heightPath);
    if (!input.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        if (error) *error = "cannot read height map " + heightPath + ": " + input.geterror();
        return false;
    }
    const OIIO::ROI roi = input.roi();
    HeightField field;
    field.width = roi.width();
    field.height = roi.height();
    field.values.resize(static_cast<size_t>(field.width) * field.height);
    input.get_pixels(OIIO::ROI(roi.xbegin, roi.xend, roi.ybegin, roi.yend, 0, 1, 0, 1), OIIO::TypeDesc::FLOAT,
                     field.values.data());
    const std::vector<float> rgb = bakeNormalMap(field, strength, extent);

    std::string ext = std::filesystem::path(normalPath).extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    OIIO::TypeDesc format = ext == ".exr" ? OIIO::TypeDesc::FLOAT
                            : (ext == ".png" || ext == ".tif" || ext == ".tiff") ? OIIO::TypeDesc::UINT16
                                                                                 : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(field.width, field.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf output(spec, const_cast<float*>(rgb.data()));
    output.set_write_format(format);
    // Beside the target, then renamed over it: a failure never leaves a truncated normal map.
    const std::string tmp = normalPath + ".tmp-" + std::to_string(::getpid()) + ext;
    if (!output.write(tmp)) {
        if (error) *error = "cannot write " + normalPath + ": " + output.geterror();
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, normalPath, ec);
    if (ec) {
        if (error) *error = "cannot write " + normalPath + ": " + ec.message();
        std::filesystem::remove(tmp, ec);
        return false;
    }
    return true;
}

}  // namespace render
