#include "io/image_io.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include <climits>
#include <csignal>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/exr_file.h"
#include "io/hdr_file.h"
#include "io/png_file.h"
#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The temporary file writeFileAtomically is filling, for the SIGINT/SIGTERM handler: a fixed
// buffer, set and cleared with both signals blocked, so the handler only reads it.
char pendingPath[PATH_MAX];
volatile std::sig_atomic_t pending = 0;
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM};
struct sigaction previousAction[2];

void removePendingFile(int signal) {
    const int savedErrno = errno;
    if (pending) ::unlink(pendingPath);
    pending = 0;
    // Then terminate as the signal would have: the earlier disposition, raised again (delivered
    // when this handler returns).
    for (int k = 0; k < 2; ++k) {
        if (kCleanupSignals[k] == signal) ::sigaction(signal, &previousAction[k], nullptr);
    }
    ::raise(signal);
    errno = savedErrno;
}

// SIGINT and SIGTERM held back in this thread for the object's lifetime.
class SignalsBlocked {
public:
    SignalsBlocked() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : kCleanupSignals) sigaddset(&set, s);
        ::pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsBlocked() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsBlocked(const SignalsBlocked&) = delete;
    SignalsBlocked& operator=(const SignalsBlocked&) = delete;

private:
    sigset_t old_;
};

// While alive, SIGINT and SIGTERM remove `temporary` before ending the process (a signal that
// was ignored stays ignored). Made with both signals blocked; one at a time.
class TemporaryFileGuard {
public:
    explicit TemporaryFileGuard(const char* temporary) {
        std::snprintf(pendingPath, sizeof pendingPath, "%s", temporary);
        pending = 1;
        struct sigaction action {};
        action.sa_handler = removePendingFile;
        sigemptyset(&action.sa_mask);
        for (int k = 0; k < 2; ++k) {
            ::sigaction(kCleanupSignals[k], nullptr, &previousAction[k]);
            installed_[k] = previousAction[k].sa_handler != SIG_IGN;
            if (installed_[k]) ::sigaction(kCleanupSignals[k], &action, nullptr);
        }
    }
    ~TemporaryFileGuard() {
        SignalsBlocked blocked;
        pending = 0;
        for (int k = 0; k < 2; ++k) {
            if (installed_[k]) ::sigaction(kCleanupSignals[k], &previousAction[k], nullptr);
        }
    }
    TemporaryFileGuard(const TemporaryFileGuard&) = delete;
    TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;

private:
    bool installed_[2] = {false, false};
};

}  // namespace

ImageFormat imageFormatFor(const std::string& path) {
    std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".pfm") return ImageFormat::Pfm;
    if (ext == ".exr") return ImageFormat::Exr;
    if (ext == ".hdr") return ImageFormat::Hdr;
    throw SceneError(path + ": unsupported output format \"" + ext +
                     "\" (expected .png, .exr, .hdr or .pfm)");
}

const char* imageFormatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png: return "png";
        case ImageFormat::Pfm: return "pfm";
        case ImageFormat::Exr: return "exr";
        case ImageFormat::Hdr: return "hdr";
    }
    return "unknown";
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
    const std::streamoff headerEnd = in.tellg();
    const std::size_t dataStart = headerEnd < 0 ? bytes.size() : static_cast<std::size_t>(headerEnd) + 1;  // one whitespace byte
    // Compared as a pixel count, so that no width x height overflows the byte count.
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    if (dataStart > bytes.size() || pixels > (bytes.size() - dataStart) / 12) {
        throw SceneError(sourceName + ": truncated PFM data");
    }
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        std::size_t rowStart = dataStart + static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) * 12;
        std::memcpy(&image.at(0, y), bytes.data() + rowStart, static_cast<std::size_t>(width) * 12);
    }
    return image;
}

Image readPfm(const std::string& path) {
    const std::string text = readTextFile(path, "PFM file");
    return decodePfm(std::vector<std::uint8_t>(text.begin(), text.end()), path);
}

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes,
                         const std::function<void()>& midWrite) {
    namespace fs = std::filesystem;
    static std::mutex oneAtATime;  // the signal handler knows one temporary file
    const std::lock_guard lock(oneAtATime);
    fs::path target(path);
    fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string hidden = ".";
    hidden += target.filename().string();
    hidden += ".XXXXXX";
    std::string pattern = (folder / hidden).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (name.size() > sizeof pendingPath) throw SceneError(path + ": cannot create output file: path too long");
    // The file is registered for removal before any signal can see it exist.
    std::optional<TemporaryFileGuard> guard;
    int fd = -1, createError = 0;
    {
        SignalsBlocked blocked;
        fd = mkstemp(name.data());
        createError = errno;
        if (fd >= 0) guard.emplace(name.data());
    }
    if (fd < 0) throw SceneError(path + ": cannot create output file: " + std::strerror(createError));
    auto fail = [&](const std::string& what, int error) {
        if (fd >= 0) ::close(fd);
        ::unlink(name.data());
        throw SceneError(path + ": " + what + ": " + std::strerror(error));
    };
    auto writeAll = [&](std::size_t from, std::size_t to) {
        while (from < to) {
            ssize_t n = ::write(fd, bytes.data() + from, to - from);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) fail("write failed", errno);
            from += static_cast<std::size_t>(n);
        }
    };
    writeAll(0, bytes.size() / 2);
    if (midWrite) midWrite();
    writeAll(bytes.size() / 2, bytes.size());
    // Readable like a file made with the usual umask (mkstemp creates 0600).
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::fsync(fd) != 0) fail("write failed", errno);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) fail("write failed", errno);
    if (std::rename(name.data(), path.c_str()) != 0) fail("cannot rename output into place", errno);
}

namespace {

// Refuses a layer writeImageFile cannot store: a bad name, channel count or value count.
void checkLayer(const std::string& path, const ImageLayer& layer, std::size_t pixels) {
    const bool named = !layer.name.empty() && std::all_of(layer.name.begin(), layer.name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-';
    });
    if (!named) throw SceneError(path + ": layer \"" + layer.name + "\": a layer name is letters, digits, '_' and '-'");
    if (layer.channels != 1 && layer.channels != 3) {
        throw SceneError(path + ": layer \"" + layer.name + "\" has " + std::to_string(layer.channels) + " channels (expected 1 or 3)");
    }
    if (layer.values.size() != pixels * std::size_t(layer.channels)) {
        throw SceneError(path + ": layer \"" + layer.name + "\" holds " + std::to_string(layer.values.size()) + " values (expected " +
                         std::to_string(pixels * std::size_t(layer.channels)) + ")");
    }
}

// A layer as an image of the beauty's size (a one-channel layer in all three channels).
Image layerImage(const ImageLayer& layer, int width, int height) {
    Image image(width, height);
    const std::size_t k = std::size_t(layer.channels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (std::size_t c = 0; c < 3; ++c) image.pixels[i][int(c)] = layer.values[i * k + (k == 1 ? 0 : c)];
    }
    return image;
}

// One image in a format without layers.
std::vector<std::uint8_t> encodeFlat(ImageFormat format, const std::string& path, const Image& image, int channels,
                                     const ImageMetadata& metadata, const ImageEncoding& encoding) {
    if (format == ImageFormat::Png) return encodePng(image, channels, metadata, encoding.pngBits, encoding.transfer, path);
    if (format == ImageFormat::Hdr) return encodeHdr(image, path);
    return encodePfm(image);
}

}  // namespace

std::string layerFilePath(const std::string& path, const std::string& layer) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "." + layer + p.extension().string())).string();
}

void writeImageFile(const std::string& path, const ImageFile& file, const ImageEncoding& encoding) {
    const ImageFormat format = imageFormatFor(path);
    const std::size_t pixels = file.beauty.pixels.size();
    if (file.beauty.width <= 0 || file.beauty.height <= 0 || pixels != std::size_t(file.beauty.width) * std::size_t(file.beauty.height)) {
        throw SceneError(path + ": cannot write an image of " + std::to_string(file.beauty.width) + "x" +
                         std::to_string(file.beauty.height) + " pixels");
    }
    std::set<std::string> names;
    for (const ImageLayer& layer : file.layers) {
        checkLayer(path, layer, pixels);
        if (!names.insert(layer.name).second) throw SceneError(path + ": layer \"" + layer.name + "\" given twice");
    }
    ImageFile exposed = file;
    if (encoding.exposure != 0.0) {
        const float scale = exposureScale(encoding.exposure);
        for (glm::vec3& p : exposed.beauty.pixels) p *= scale;
    }
    if (format == ImageFormat::Exr) {
        writeFileAtomically(path, encodeExr(exposed, encoding.exrPixels, path));
        return;
    }
    for (const ImageLayer& layer : file.layers) {
        const std::string layerPath = layerFilePath(path, layer.name);
        writeFileAtomically(layerPath, encodeFlat(format, layerPath, layerImage(layer, file.beauty.width, file.beauty.height),
                                                  layer.channels, file.metadata, encoding));
    }
    writeFileAtomically(path, encodeFlat(format, path, exposed.beauty, 3, file.metadata, encoding));
}

void writeImage(const std::string& path, const Image& image) { writeImageFile(path, ImageFile{.beauty = image}, ImageEncoding{}); }

}  // namespace eclair
