#include "io/exr_file.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <set>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "scene/errors.h"

namespace eclair {
namespace {

constexpr std::uint64_t kMaxExrPixels = std::uint64_t(1) << 28;

class MemoryOutput : public Imf::OStream {
public:
    explicit MemoryOutput(const std::string& name) : Imf::OStream(name.c_str()) {}
    void write(const char c[], int n) override {
        const std::size_t end = position_ + std::size_t(n);
        if (end > bytes_.size()) bytes_.resize(end);
        std::memcpy(bytes_.data() + position_, c, std::size_t(n));
        position_ = end;
    }
    std::uint64_t tellp() override { return position_; }
    void seekp(std::uint64_t pos) override { position_ = std::size_t(pos); }
    std::vector<std::uint8_t> take() { return std::move(bytes_); }

private:
    std::vector<std::uint8_t> bytes_;
    std::size_t position_ = 0;
};

class MemoryInput : public Imf::IStream {
public:
    MemoryInput(const std::vector<std::uint8_t>& bytes, const std::string& name) : Imf::IStream(name.c_str()), bytes_(bytes) {}
    bool read(char c[], int n) override {
        if (position_ > bytes_.size() || bytes_.size() - position_ < std::size_t(n)) throw std::runtime_error("unexpected end of file");
        std::memcpy(c, bytes_.data() + position_, std::size_t(n));
        position_ += std::size_t(n);
        return position_ < bytes_.size();
    }
    std::uint64_t tellg() override { return position_; }
    void seekg(std::uint64_t pos) override { position_ = std::size_t(pos); }

private:
    const std::vector<std::uint8_t>& bytes_;
    std::size_t position_ = 0;
};

// One channel of the file: its name and where its floats are (every `stride`-th from `first`).
struct Plane {
    std::string name;
    const float* first;
    std::size_t stride;
};

std::vector<Plane> planesOf(const ImageFile& file) {
    std::vector<Plane> planes;
    const float* beauty = file.beauty.pixels.empty() ? nullptr : &file.beauty.pixels[0].x;
    for (int c = 0; c < 3; ++c) planes.push_back({std::string(1, "RGB"[c]), beauty ? beauty + c : nullptr, 3});
    for (const ImageLayer& layer : file.layers) {
        const std::size_t k = std::size_t(layer.channels);
        if (k == 1) {
            planes.push_back({layer.name + ".Y", layer.values.data(), 1});
        } else {
            for (std::size_t c = 0; c < 3; ++c) planes.push_back({layer.name + "." + "RGB"[c], layer.values.data() + c, k});
        }
    }
    return planes;
}

template <typename T>
std::vector<T> gathered(const Plane& plane, std::size_t count) {
    std::vector<T> out(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = T(plane.first[i * plane.stride]);
    return out;
}

}  // namespace

std::vector<std::uint8_t> encodeExr(const ImageFile& file, ExrPixels pixels, const std::string& path) {
    const int width = file.beauty.width, height = file.beauty.height;
    const std::size_t count = file.beauty.pixels.size();
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [key, value] : file.metadata.entries) {
        if (key.empty() || header.find(key) != header.end()) {
            throw SceneError(path + ": metadata key \"" + key + "\" cannot be an EXR attribute (it is empty or one of EXR's own)");
        }
        header.insert(key, Imf::StringAttribute(value));
    }
    const Imf::PixelType type = pixels == ExrPixels::Half ? Imf::HALF : Imf::FLOAT;
    const std::size_t size = pixels == ExrPixels::Half ? sizeof(Imath::half) : sizeof(float);
    std::vector<Plane> planes = planesOf(file);
    std::vector<std::vector<Imath::half>> halves;
    std::vector<std::vector<float>> floats;
    Imf::FrameBuffer frame;
    for (const Plane& plane : planes) {
        header.channels().insert(plane.name, Imf::Channel(type));
        char* base = nullptr;
        if (pixels == ExrPixels::Half) {
            base = reinterpret_cast<char*>(halves.emplace_back(gathered<Imath::half>(plane, count)).data());
        } else {
            base = reinterpret_cast<char*>(floats.emplace_back(gathered<float>(plane, count)).data());
        }
        frame.insert(plane.name, Imf::Slice(type, base, size, size * std::size_t(width)));
    }
    try {
        MemoryOutput out(path);
        {
            Imf::OutputFile exr(out, header);
            exr.setFrameBuffer(frame);
            exr.writePixels(height);
        }
        return out.take();
    } catch (const std::exception& e) {
        throw SceneError(path + ": EXR encoding failed: " + e.what());
    }
}

StoredImage decodeExr(const std::vector<std::uint8_t>& bytes, const std::string& sourceName) {
    StoredImage stored{.encoding = PixelEncoding::Linear, .bitsPerChannel = 32, .format = "EXR"};
    try {
        MemoryInput in(bytes, sourceName);
        Imf::InputFile exr(in);
        const Imf::Header& header = exr.header();
        const Imath::Box2i window = header.dataWindow();
        const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
        const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
        if (width <= 0 || height <= 0 || std::uint64_t(width) * std::uint64_t(height) > kMaxExrPixels) {
            throw SceneError(sourceName + ": EXR data window of " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels (expected 1 to 2^28 pixels)");
        }
        const Imf::ChannelList& channels = header.channels();
        const bool rgb = channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B");
        if (!rgb && !channels.findChannel("Y")) throw SceneError(sourceName + ": EXR file has no R, G, B or Y channels");
        bool allHalf = true;
        for (const char* name : {"R", "G", "B", "Y"}) {
            const Imf::Channel* c = channels.findChannel(name);
            if (c && (rgb ? *name != 'Y' : *name == 'Y') && c->type != Imf::HALF) allHalf = false;
        }
        stored.bitsPerChannel = allHalf ? 16 : 32;
        const std::size_t count = std::size_t(width) * std::size_t(height);
        // Every channel read as float into a plane of its own, then interleaved.
        std::vector<std::pair<std::string, std::vector<float>>> planes;
        auto want = [&](const std::string& name) { planes.emplace_back(name, std::vector<float>(count)); };
        if (rgb) {
            for (const char* c : {"R", "G", "B"}) want(c);
        } else {
            want("Y");
        }
        std::set<std::string> layerNames;
        channels.layers(layerNames);
        std::vector<std::pair<std::string, int>> layers;
        for (const std::string& layer : layerNames) {
            const std::string prefix = layer + ".";
            if (channels.findChannel(prefix + "R") && channels.findChannel(prefix + "G") && channels.findChannel(prefix + "B")) {
                for (const char* c : {"R", "G", "B"}) want(prefix + c);
                layers.emplace_back(layer, 3);
            } else if (channels.findChannel(prefix + "Y")) {
                want(prefix + "Y");
                layers.emplace_back(layer, 1);
            }
        }
        Imf::FrameBuffer frame;
        const std::size_t xStride = sizeof(float), yStride = sizeof(float) * std::size_t(width);
        for (auto& [name, values] : planes) {
            // The slice's origin is pixel (0, 0), which the data window may not hold.
            char* origin = reinterpret_cast<char*>(values.data()) - std::ptrdiff_t(window.min.x) * std::ptrdiff_t(xStride) -
                           std::ptrdiff_t(window.min.y) * std::ptrdiff_t(yStride);
            frame.insert(name, Imf::Slice(Imf::FLOAT, origin, xStride, yStride));
        }
        exr.setFrameBuffer(frame);
        exr.readPixels(window.min.y, window.max.y);
        Image& beauty = stored.file.beauty;
        beauty = Image(int(width), int(height));
        for (std::size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 3; ++c) beauty.pixels[i][c] = planes[rgb ? std::size_t(c) : 0].second[i];
        }
        std::size_t next = rgb ? 3 : 1;
        for (const auto& [name, k] : layers) {
            ImageLayer layer{.name = name, .channels = k, .values = std::vector<float>(count * std::size_t(k))};
            for (int c = 0; c < k; ++c, ++next) {
                for (std::size_t i = 0; i < count; ++i) layer.values[i * std::size_t(k) + std::size_t(c)] = planes[next].second[i];
            }
            stored.file.layers.push_back(std::move(layer));
        }
        for (auto a = header.begin(); a != header.end(); ++a) {
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&a.attribute())) stored.file.metadata.set(a.name(), s->value());
        }
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& e) {
        throw SceneError(sourceName + ": not a readable EXR file (" + e.what() + ")");
    }
    return stored;
}

}  // namespace eclair
