// Texture loading: OpenImageIO's ImageCache, linear light, MIP levels filtered a band of rows at a time.
#include "render/mip_chain.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>

#include "render/set_error.h"
#include "render/srgb.h"

namespace render {

namespace {

// Rows of a level made per resize call, and read per band of a level given as it is: memory stays
// a few megabytes a band whatever the width, and the calls stay few.
constexpr int kBandRows = 32;

std::size_t valueCount(int width, int height) { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4; }

int levelSide(int side, int level) { return std::max(1, side >> level); }

using CachePtr = std::unique_ptr<OIIO::ImageCache, void (*)(OIIO::ImageCache*)>;

// A cache of its own per load: a file changed on disk is read afresh, and its tiles go with it.
CachePtr openCache() {
    CachePtr cache(OIIO::ImageCache::create(false), [](OIIO::ImageCache* c) { OIIO::ImageCache::destroy(c); });
    cache->attribute("max_memory_MB", 16.0f);  // a few bands: the levels are read top to bottom, once
    cache->attribute("autotile", 64);  // a scanline file is cached in bands of 64 full-width rows
    cache->attribute("autoscanline", 1);
    // Colour with straight alpha is what a texture node outputs: ask readers not to premultiply
    // (PNG); files that store premultiplied colour (EXR) are divided back below.
    cache->attribute("unassociatedalpha", 1);
    cache->attribute("max_open_files", 4);
    return cache;
}

// One level as rows counted from the bottom: linear light, straight alpha.
struct LevelSource {
    int width = 0;
    int height = 0;
    std::function<bool(int first, int count, float* rgba, std::string* error)> fetch;
};

// What every level read from the file shares.
struct FileFormat {
    OIIO::ImageCache* cache = nullptr;
    OIIO::ustring name;
    std::string path;
    int channels = 0;  // read from the file: at most 4 (a header may claim thousands)
    bool premultiplied = false;
    bool srgb = false;
};

// Level `miplevel` of the file: rows flipped to bottom-up, expanded to RGBA, premultiplication
// undone, sRGB decoded (colour only: alpha is linear coverage).
LevelSource fileLevel(const FileFormat& file, const OIIO::ImageSpec& spec, int miplevel) {
    auto buffer = std::make_shared<std::vector<float>>();
    LevelSource source;
    source.width = spec.width;
    source.height = spec.height;
    source.fetch = [&file, spec, miplevel, buffer](int first, int count, float* out, std::string* error) {
        const int top = spec.height - first - count;  // the file counts rows from the top
        const int channels = file.channels;
        const std::size_t rowValues = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(channels);
        buffer->resize(rowValues * static_cast<std::size_t>(count));
        if (!file.cache->get_pixels(file.name, 0, miplevel, spec.x, spec.x + spec.width, spec.y + top,
                                    spec.y + top + count, spec.z, spec.z + 1, 0, channels, OIIO::TypeDesc::FLOAT,
                                    buffer->data())) {
            const std::string reason = file.cache->geterror();
            setError(error, "cannot read texture \"" + file.path + "\": " + (reason.empty() ? "unreadable pixels" : reason));
            return false;
        }
        const bool grey = channels < 3;
        for (int i = 0; i < count; ++i) {
            const float* src = buffer->data() + static_cast<std::size_t>(count - 1 - i) * rowValues;
            float* dst = out + valueCount(spec.width, i);
            for (int x = 0; x < spec.width; ++x, src += channels, dst += 4) {
                dst[0] = src[0];
                dst[1] = grey ? src[0] : src[1];
                dst[2] = grey ? src[0] : src[2];
                dst[3] = channels == 2 ? src[1] : (channels >= 4 ? src[3] : 1.0f);
                if (file.premultiplied && dst[3] > 0.0f) {
                    for (int c = 0; c < 3; ++c) dst[c] /= dst[3];
                }
                if (file.srgb) {
                    for (int c = 0; c < 3; ++c) dst[c] = srgbToLinear(dst[c]);
                }
            }
        }
        return true;
    };
    return source;
}

LevelSource memoryLevel(const MipChain::Level& level) {
    LevelSource source;
    source.width = level.width;
    source.height = level.height;
    source.fetch = [&level](int first, int count, float* out, std::string*) {
        std::copy_n(level.rgba.data() + valueCount(level.width, first), valueCount(level.width, count), out);
        return true;
    };
    return source;
}

using RowsCallback = std::function<bool(int first, int count, const float* rgba, std::string* error)>;

// Gives every row of `source` to `rows`, a band at a time from the top (the file's own order).
bool passThrough(const LevelSource& source, const RowsCallback& rows, std::string* error) {
    std::vector<float> band;
    for (int top = source.height; top > 0;) {
        const int first = std::max(0, top - kBandRows);
        band.resize(valueCount(source.width, top - first));
        if (!source.fetch(first, top - first, band.data(), error) || !rows(first, top - first, band.data(), error))
            return false;
        top = first;
    }
    return true;
}

// Makes `target` (sized already) from `source`, a band of target rows at a time from the top, with
// OpenImageIO's resize on premultiplied values. Each band reads the source rows under its kernel
// and a margin; both images carry the whole level as their full window, which is what resize maps
// between, so a band filters exactly as the whole level would (a test holds it to that). The
// source's rows go to `sourceRows` on the way, each once, when it is given.
bool filterLevel(const LevelSource& source, MipChain::Level& target, bool hasAlpha, const RowsCallback* sourceRows,
                 const std::string& path, std::string* error) {
    const double scale = static_cast<double>(source.height) / static_cast<double>(target.height);
    // The default Blackman-Harris kernel is 3 target texels wide: 1.5 * scale source rows each side.
    const int margin = static_cast<int>(std::ceil(2.0 * scale)) + 2;
    std::vector<float> band;
    int sentFrom = source.height;  // source rows from here up have gone to sourceRows
    for (int end = target.height; end > 0;) {
        const int begin = std::max(0, end - kBandRows);
        const int low = begin == 0 ? 0 : std::max(0, static_cast<int>(std::floor(begin * scale)) - margin);
        const int high = end == target.height ? source.height
                                              : std::min(source.height, static_cast<int>(std::ceil(end * scale)) + margin);
        band.resize(valueCount(source.width, high - low));
        if (!source.fetch(low, high - low, band.data(), error)) return false;
        if (sourceRows && low < sentFrom) {
            if (!(*sourceRows)(low, std::min(high, sentFrom) - low, band.data(), error)) return false;
            sentFrom = low;
        }
        if (hasAlpha) {  // transparent texels lend no colour
            for (std::size_t i = 0; i < band.size(); i += 4)
                for (int c = 0; c < 3; ++c) band[i + static_cast<std::size_t>(c)] *= band[i + 3];
        }
        OIIO::ImageSpec sourceSpec(source.width, high - low, 4, OIIO::TypeDesc::FLOAT);
        sourceSpec.y = low;
        sourceSpec.full_x = sourceSpec.full_y = 0;
        sourceSpec.full_width = source.width;
        sourceSpec.full_height = source.height;
        OIIO::ImageSpec targetSpec(target.width, end - begin, 4, OIIO::TypeDesc::FLOAT);
        targetSpec.y = begin;
        targetSpec.full_x = targetSpec.full_y = 0;
        targetSpec.full_width = target.width;
        targetSpec.full_height = target.height;
        const OIIO::ImageBuf sourceBuf(sourceSpec, band.data());
        float* out = target.rgba.data() + valueCount(target.width, begin);
        OIIO::ImageBuf targetBuf(targetSpec, out);
        if (!OIIO::ImageBufAlgo::resize(targetBuf, sourceBuf, "blackman-harris", 0.0f, targetBuf.roi())) {
            setError(error, "texture \"" + path + "\": building the MIP chain failed: " + targetBuf.geterror());
            return false;
        }
        for (float* v = out; v != out + valueCount(target.width, end - begin); v += 4) {
            if (hasAlpha && v[3] != 0.0f && v[3] != 1.0f) {
                for (int c = 0; c < 3; ++c) v[c] /= v[3];
            }
            // Negative light is meaningless and a byte cannot hold it; the filter is nearly positive anyway.
            for (int c = 0; c < 4; ++c) v[c] = std::max(v[c], 0.0f);
        }
        end = begin;
    }
    return true;
}

bool streamOrThrow(const std::string& path, const std::string& colorspace, const MipSink& sink, std::string* error) {
    if (colorspace != "srgb" && colorspace != "linear") {
        setError(error, "texture \"" + path + "\": unknown colorspace \"" + colorspace +
                            "\" (expected one of: srgb, linear)");
        return false;
    }
    const CachePtr cache = openCache();
    FileFormat file;
    file.cache = cache.get();
    file.name = OIIO::ustring(path);
    file.path = path;
    OIIO::ImageSpec spec;
    if (!cache->get_imagespec(file.name, spec, 0, 0, true)) {
        const std::string reason = cache->geterror();
        setError(error, "cannot read texture \"" + path + "\": " + (reason.empty() ? "unreadable file" : reason));
        return false;
    }
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        setError(error, "cannot read texture \"" + path + "\": empty image");
        return false;
    }
    // The header's claim is checked before anything is allocated: a small file may claim any size.
    if (std::string tooLarge = checkTextureSize(path, spec.width, spec.height); !tooLarge.empty()) {
        setError(error, tooLarge);
        return false;
    }
    file.channels = std::min(spec.nchannels, 4);
    file.srgb = colorspace == "srgb";
    const bool hasAlpha = file.channels == 2 || file.channels >= 4;
    file.premultiplied = hasAlpha && spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;

    MipFormat format;
    format.width = spec.width;
    format.height = spec.height;
    format.srgb = file.srgb;
    const auto base = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
    format.floatSource = base != OIIO::TypeDesc::UINT8 && base != OIIO::TypeDesc::INT8 && base != OIIO::TypeDesc::HALF;
    format.levels = 1;
    while (levelSide(spec.width, format.levels - 1) > 1 || levelSide(spec.height, format.levels - 1) > 1) ++format.levels;
    // The file's own levels, as long as each has the size GL gives that level.
    std::vector<OIIO::ImageSpec> fileSpecs{spec};
    int fileMipLevels = 1;
    cache->get_image_info(file.name, 0, 0, OIIO::ustring("miplevels"), OIIO::TypeInt, &fileMipLevels);
    for (int level = 1; level < std::min(fileMipLevels, format.levels); ++level) {
        OIIO::ImageSpec levelSpec;
        if (!cache->get_imagespec(file.name, levelSpec, 0, level, true) ||
            levelSpec.width != levelSide(spec.width, level) || levelSpec.height != levelSide(spec.height, level))
            break;
        fileSpecs.push_back(levelSpec);
    }
    cache->geterror();  // a level that is not there is no error
    format.fileLevels = static_cast<int>(fileSpecs.size());
    if (!sink.begin(format, error)) return false;

    MipChain::Level filtered;  // the last level made here: the source of the next one
    for (int level = 0; level < format.levels; ++level) {
        const bool fromFile = level < format.fileLevels;
        const LevelSource source = fromFile ? fileLevel(file, fileSpecs[static_cast<std::size_t>(level)], level)
                                            : memoryLevel(filtered);
        const RowsCallback rows = [&sink, level](int first, int count, const float* rgba, std::string* e) {
            return sink.rows(level, first, count, rgba, e);
        };
        if (level + 1 == format.levels || level + 1 < format.fileLevels) {
            // Nothing to make from this level: a file level goes to the sink as it is (one made
            // here went already).
            if (fromFile && !passThrough(source, rows, error)) return false;
            continue;
        }
        MipChain::Level next;
        next.width = levelSide(spec.width, level + 1);
        next.height = levelSide(spec.height, level + 1);
        next.rgba.resize(valueCount(next.width, next.height));
        if (!filterLevel(source, next, hasAlpha, fromFile ? &rows : nullptr, path, error)) return false;
        filtered = std::move(next);
        const RowsCallback nextRows = [&sink, level](int first, int count, const float* rgba, std::string* e) {
            return sink.rows(level + 1, first, count, rgba, e);
        };
        if (!passThrough(memoryLevel(filtered), nextRows, error)) return false;
    }
    return true;
}

}  // namespace

bool streamMipLevels(const std::string& path, const std::string& colorspace, const MipSink& sink, std::string* error) {
    try {
        return streamOrThrow(path, colorspace, sink, error);
    } catch (const std::bad_alloc&) {
        // Within the pixel budget this means the machine is short of memory, not a bad file.
        setError(error, "texture \"" + path + "\": not enough memory to load it");
        return false;
    }
}

std::optional<MipChain> loadMipChain(const std::string& path, const std::string& colorspace, std::string* error) {
    MipChain chain;
    MipSink sink;
    sink.begin = [&chain](const MipFormat& format, std::string*) {
        chain.srgb = format.srgb;
        chain.floatSource = format.floatSource;
        chain.levels.resize(static_cast<std::size_t>(format.levels));
        for (int i = 0; i < format.levels; ++i) {
            MipChain::Level& level = chain.levels[static_cast<std::size_t>(i)];
            level.width = levelSide(format.width, i);
            level.height = levelSide(format.height, i);
            level.rgba.resize(valueCount(level.width, level.height));
        }
        return true;
    };
    sink.rows = [&chain](int level, int first, int count, const float* rgba, std::string*) {
        MipChain::Level& target = chain.levels[static_cast<std::size_t>(level)];
        std::copy_n(rgba, valueCount(target.width, count), target.rgba.data() + valueCount(target.width, first));
        return true;
    };
    try {
        if (!streamMipLevels(path, colorspace, sink, error)) return std::nullopt;
    } catch (const std::bad_alloc&) {
        setError(error, "texture \"" + path + "\": not enough memory to load it");
        return std::nullopt;
    }
    return chain;
}

std::string checkTextureSize(const std::string& path, long long width, long long height) {
    if (width <= kMaxTextureSide && height <= kMaxTextureSide && width * height <= kMaxTexturePixels) return "";
    const long long megapixels = (width * height + 500000) / 1000000;
    return "texture \"" + path + "\" is " + std::to_string(width) + "x" + std::to_string(height) + " (" +
           std::to_string(megapixels) + " megapixels), over the limit of " + std::to_string(kMaxTextureSide) +
           " pixels a side and " + std::to_string(kMaxTexturePixels / 1000000) +
           " megapixels (8192x8192) a texture: scale it down";
}

}  // namespace render
