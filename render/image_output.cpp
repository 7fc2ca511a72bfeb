// Image encoding through OpenImageIO with a write-to-temporary-then-rename commit.
#include "render/image_output.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "render/srgb.h"
#include "render/set_error.h"

namespace render {

namespace {

enum class Format { Png, Jpeg, Exr };

// A name unique to this process and call, in the destination's folder so the rename stays on
// one file system (and therefore atomic).
std::filesystem::path temporaryPath(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path tmp = path;
    tmp += "." + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp";
    return tmp;
}

}  // namespace

bool writeImage(const std::string& path, const Image& image, std::string* error, const WriteOptions& options) {
    const std::filesystem::path target(path);
    std::string ext = target.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    Format format;
    if (ext == ".png") {
        format = Format::Png;
    } else if (ext == ".jpg" || ext == ".jpeg") {
        format = Format::Jpeg;
    } else if (ext == ".exr") {
        format = Format::Exr;
    } else {
        setError(error, "cannot write \"" + path + "\": unknown image extension \"" + ext +
                            "\" (expected one of: .png, .jpg, .jpeg, .exr)");
        return false;
    }
    const auto pixelCount = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.width <= 0 || image.height <= 0 || image.pixels.size() != pixelCount * 4) {
        setError(error, "cannot write \"" + path + "\": the image is empty or its pixel count does not match its size");
        return false;
    }

    const int channels = format == Format::Jpeg ? 3 : 4;
    OIIO::ImageSpec spec(image.width, image.height, channels,
                         format == Format::Exr ? (options.exrHalf ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT)
                                               : OIIO::TypeDesc::UINT8);
    std::vector<std::uint8_t> bytes;
    if (format == Format::Exr) {
        spec.attribute("compression", "zip");
    } else {
        // Encode here rather than through OIIO's colour management, whose sRGB needs a config.
        bytes.resize(pixelCount * static_cast<std::size_t>(channels));
        for (std::size_t i = 0; i < pixelCount; ++i) {
            for (int c = 0; c < channels; ++c) {
                const float v = image.pixels[i * 4 + static_cast<std::size_t>(c)];
                bytes[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
                    toByte(c == 3 ? v : linearToSrgb(v));
            }
        }
        spec.attribute("oiio:ColorSpace", "sRGB");
        // Our alpha is straight, as PNG stores it: OIIO must not divide the colour by it.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (format == Format::Jpeg) spec.attribute("CompressionQuality", 95);
        // zlib level 3: renders are smooth images, and level 6 (the default) took as long as a
        // draw in the batch benchmark for a few percent smaller files.
        if (format == Format::Png) spec.attribute("png:compressionLevel", 3);
    }

    // The plugin is chosen by the real name; the bytes go to the temporary one.
    auto output = OIIO::ImageOutput::create(path);
    if (!output) {
        setError(error, "cannot write \"" + path + "\": " + OIIO::geterror());
        return false;
    }
    const std::filesystem::path tmp = temporaryPath(target);
    auto fail = [&](const std::string& reason) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        setError(error, "cannot write \"" + path + "\": " + reason);
        return false;
    };
    if (!output->open(tmp.string(), spec)) return fail(output->geterror());
    const bool written = format == Format::Exr
                             ? output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())
                             : output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    const std::string writeError = written ? std::string() : output->geterror();
    const bool closed = output->close();
    if (!written) return fail(writeError);
    if (!closed) return fail(output->geterror());
    output.reset();

    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec) return fail(ec.message());
    return true;
}

}  // namespace render
