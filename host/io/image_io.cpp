#include "io/image_io.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <stb_image_write.h>

#include "scene/errors.h"

namespace eclair {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::vector<std::uint8_t> encodePng(const Image& image) {
    std::vector<std::uint8_t> rgb(image.pixels.size() * 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) rgb[3 * i + static_cast<std::size_t>(c)] = encodeSrgb8(image.pixels[i][c]);
    }
    std::vector<std::uint8_t> png;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        auto* bytes = static_cast<std::uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (stbi_write_png_to_func(append, &png, image.width, image.height, 3, rgb.data(),
                               image.width * 3) == 0) {
        throw std::runtime_error("PNG encoding failed");
    }
    return png;
}

}  // namespace

ImageFormat imageFormatFor(const std::string& path) {
    std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".pfm") return ImageFormat::Pfm;
    throw SceneError(path + ": unsupported output format \"" + ext +
                     "\" (expected .png or .pfm)");
}

std::uint8_t encodeSrgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also NaN
    float v = linearToSrgb(std::min(linear, 1.0f));
    return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

std::vector<std::uint8_t> encodePfm(const Image& image) {
    // Header "PF\n<w> <h>\n-1.0\n": colour, little-endian (negative scale); rows bottom first.
    std::string header = "PF\n" + std::to_string(image.width) + " " +
                         std::to_string(image.height) + "\n-1.0\n";
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    bytes.reserve(bytes.size() + image.pixels.size() * 12);
    static_assert(std::endian::native == std::endian::little, "PFM writer assumes little-endian");
    for (int y = image.height - 1; y >= 0; --y) {
        const auto* row = reinterpret_cast<const std::uint8_t*>(&image.at(0, y));
        bytes.insert(bytes.end(), row, row + static_cast<std::size_t>(image.width) * 12);
    }
    return bytes;
}

Image decodePfm(const std::vector<std::uint8_t>& bytes, const std::string& sourceName) {
    std::string text(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(bytes.size(), 256)));
    std::istringstream in(text);
    std::string magic;
    int width = 0, height = 0;
    double scale = 0.0;
    in >> magic >> width >> height >> scale;
    if (!in || magic != "PF" || width <= 0 || height <= 0 || scale >= 0.0) {
        throw SceneError(sourceName + ": not a little-endian colour PFM file");
    }
    auto dataStart = static_cast<std::size_t>(in.tellg()) + 1;  // one whitespace byte
    std::size_t need = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 12;
    if (bytes.size() < dataStart + need) throw SceneError(sourceName + ": truncated PFM data");
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        std::size_t rowStart = dataStart + static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) * 12;
        std::memcpy(&image.at(0, y), bytes.data() + rowStart, static_cast<std::size_t>(width) * 12);
    }
    return image;
}

Image readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path + ": cannot open: " + std::strerror(errno));
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return decodePfm(bytes, path);
}

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string hidden = ".";
    hidden += target.filename().string();
    hidden += ".XXXXXX";
    std::string pattern = (folder / hidden).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    int fd = mkstemp(name.data());
    if (fd < 0) throw SceneError(path + ": cannot create output file: " + std::strerror(errno));
    std::size_t written = 0;
    while (written < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            int error = errno;
            ::close(fd);
            ::unlink(name.data());
            throw SceneError(path + ": write failed: " + std::strerror(error));
        }
        written += static_cast<std::size_t>(n);
    }
    // Readable like a file made with the usual umask (mkstemp creates 0600).
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        int error = errno;
        ::unlink(name.data());
        throw SceneError(path + ": write failed: " + std::strerror(error));
    }
    if (std::rename(name.data(), path.c_str()) != 0) {
        int error = errno;
        ::unlink(name.data());
        throw SceneError(path + ": cannot rename output into place: " + std::strerror(error));
    }
}

void writeImage(const std::string& path, const Image& image) {
    switch (imageFormatFor(path)) {
        case ImageFormat::Png: writeFileAtomically(path, encodePng(image)); break;
        case ImageFormat::Pfm: writeFileAtomically(path, encodePfm(image)); break;
    }
}

}  // namespace eclair
