#include "io/png_file.h"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>

#include <png.h>

#include "scene/errors.h"

namespace eclair {
namespace {

// libpng reports errors by longjmp: every function that calls it keeps its state in one of these
// structs, reached through a pointer, so nothing it needs after the jump lives in a register.
struct PngJob {
    std::string error;
    // Writing
    int width = 0, height = 0, bits = 8, channels = 3;
    Transfer transfer = Transfer::Srgb;
    std::vector<png_bytep> rows;
    std::vector<png_text> texts;
    std::vector<std::uint8_t> out;
    // Reading
    const std::vector<std::uint8_t>* in = nullptr;
    std::size_t position = 0;
    std::vector<std::uint8_t> pixels;
    bool srgbChunk = false, linearGamma = false;
    std::vector<std::pair<std::string, std::string>> text;
};

constexpr std::uint64_t kMaxPngPixels = std::uint64_t(1) << 28;

void onError(png_structp png, png_const_charp message) {
    static_cast<PngJob*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void appendBytes(png_structp png, png_bytep data, png_size_t size) {
    auto* job = static_cast<PngJob*>(png_get_io_ptr(png));
    job->out.insert(job->out.end(), data, data + size);
}

void flushNothing(png_structp) {}

void readBytes(png_structp png, png_bytep data, png_size_t size) {
    auto* job = static_cast<PngJob*>(png_get_io_ptr(png));
    if (job->in->size() - job->position < size) png_error(png, "truncated file");
    std::memcpy(data, job->in->data() + job->position, size);
    job->position += size;
}

bool runWrite(PngJob* job) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job, onError, onWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        job->error = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, job, appendBytes, flushNothing);
    png_set_IHDR(png, info, png_uint_32(job->width), png_uint_32(job->height), job->bits,
                 job->channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (job->transfer == Transfer::Srgb) {
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    } else {
        png_set_gAMA_fixed(png, info, PNG_GAMMA_LINEAR);
        // sRGB's primaries and D65 white, in units of 1e-5.
        png_set_cHRM_fixed(png, info, 31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000);
    }
    if (!job->texts.empty()) png_set_text(png, info, job->texts.data(), int(job->texts.size()));
    png_write_info(png, info);
    png_write_image(png, job->rows.data());
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

// Latin-1 (tEXt, zTXt) to UTF-8.
std::string utf8FromLatin1(const char* text) {
    std::string out;
    for (const char* p = text; *p; ++p) {
        const auto c = static_cast<unsigned char>(*p);
        if (c < 0x80) {
            out += char(c);
        } else {
            out += char(0xC0 | (c >> 6));
            out += char(0x80 | (c & 0x3F));
        }
    }
    return out;
}

bool runRead(PngJob* job) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, job, onError, onWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        job->error = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_set_read_fn(png, job, readBytes);
    png_set_user_limits(png, 65535, 65535);
    png_read_info(png, info);
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    job->width = int(png_get_image_width(png, info));
    job->height = int(png_get_image_height(png, info));
    job->bits = png_get_bit_depth(png, info);
    job->srgbChunk = png_get_valid(png, info, PNG_INFO_sRGB) != 0;
    png_fixed_point gamma = 0;
    job->linearGamma = !job->srgbChunk && png_get_gAMA_fixed(png, info, &gamma) != 0 &&
                       std::abs(gamma - PNG_GAMMA_LINEAR) <= 1000;
    if (std::uint64_t(job->width) * std::uint64_t(job->height) > kMaxPngPixels) png_error(png, "more than 2^28 pixels");
    const std::size_t rowBytes = png_get_rowbytes(png, info);
    if (rowBytes != std::size_t(job->width) * 3 * std::size_t(job->bits / 8)) png_error(png, "unexpected row layout");
    job->pixels.resize(rowBytes * std::size_t(job->height));
    job->rows.resize(std::size_t(job->height));
    for (int y = 0; y < job->height; ++y) job->rows[std::size_t(y)] = job->pixels.data() + rowBytes * std::size_t(y);
    png_read_image(png, job->rows.data());
    png_read_end(png, info);
    png_textp texts = nullptr;
    const int count = png_get_text(png, info, &texts, nullptr);
    for (int i = 0; i < count; ++i) {
        const bool utf8 = texts[i].compression == PNG_ITXT_COMPRESSION_NONE || texts[i].compression == PNG_ITXT_COMPRESSION_zTXt;
        job->text.emplace_back(utf8FromLatin1(texts[i].key), utf8 ? std::string(texts[i].text) : utf8FromLatin1(texts[i].text));
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

// PNG keywords: 1 to 79 Latin-1 characters, no leading, trailing or double spaces; printable
// ASCII here, so that they read back as written.
bool isPngKeyword(const std::string& key) {
    if (key.empty() || key.size() > 79 || key.front() == ' ' || key.back() == ' ' || key.find("  ") != std::string::npos) return false;
    return std::all_of(key.begin(), key.end(), [](char c) { return c >= 0x20 && c <= 0x7E; });
}

bool isAscii(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, int channels, const ImageMetadata& metadata, int bits,
                                    Transfer transfer, const std::string& path) {
    if (bits != 8 && bits != 16) throw SceneError(path + ": PNG bit depth must be 8 or 16, not " + std::to_string(bits));
    PngJob job;
    job.width = image.width;
    job.height = image.height;
    job.bits = bits;
    job.channels = channels;
    job.transfer = transfer;
    const float maximum = bits == 8 ? 255.0f : 65535.0f;
    const std::size_t samples = std::size_t(channels);
    std::vector<std::uint8_t> codes(image.pixels.size() * samples * std::size_t(bits / 8));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (std::size_t c = 0; c < samples; ++c) {
            const float v = image.pixels[i][int(c)];
            const float encoded = v > 0.0f ? encodeTransfer(std::min(v, 1.0f), transfer) : 0.0f;  // NaN too
            const auto code = static_cast<std::uint32_t>(std::lround(std::clamp(encoded, 0.0f, 1.0f) * maximum));
            if (bits == 8) {
                codes[i * samples + c] = std::uint8_t(code);
            } else {  // big-endian, as PNG stores it
                codes[2 * (i * samples + c)] = std::uint8_t(code >> 8);
                codes[2 * (i * samples + c) + 1] = std::uint8_t(code & 0xFF);
            }
        }
    }
    const std::size_t rowBytes = std::size_t(image.width) * samples * std::size_t(bits / 8);
    for (int y = 0; y < image.height; ++y) job.rows.push_back(codes.data() + rowBytes * std::size_t(y));
    for (const auto& [key, value] : metadata.entries) {
        if (!isPngKeyword(key)) {
            throw SceneError(path + ": metadata key \"" + key +
                             "\" cannot be a PNG keyword (1 to 79 printable ASCII characters, no leading, trailing or double spaces)");
        }
        if (value.find('\0') != std::string::npos) throw SceneError(path + ": metadata value of \"" + key + "\" holds a NUL character");
        png_text t{};
        t.compression = isAscii(value) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
        t.key = const_cast<char*>(key.c_str());
        t.text = const_cast<char*>(value.c_str());
        t.text_length = value.size();
        t.lang = const_cast<char*>("");
        t.lang_key = const_cast<char*>("");
        job.texts.push_back(t);
    }
    if (!runWrite(&job)) throw SceneError(path + ": PNG encoding failed: " + job.error);
    return std::move(job.out);
}

StoredImage decodePng(const std::vector<std::uint8_t>& bytes, const std::string& sourceName) {
    PngJob job;
    job.in = &bytes;
    if (!runRead(&job)) throw SceneError(sourceName + ": not a readable PNG file (" + job.error + ")");
    StoredImage stored{.encoding = job.linearGamma ? PixelEncoding::Linear : PixelEncoding::Display,
                       .bitsPerChannel = job.bits, .format = "PNG"};
    Image& image = stored.file.beauty;
    image = Image(job.width, job.height);
    const float maximum = job.bits == 8 ? 255.0f : 65535.0f;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            const std::size_t k = 3 * i + c;
            const unsigned code = job.bits == 8 ? job.pixels[k] : (unsigned(job.pixels[2 * k]) << 8) | job.pixels[2 * k + 1];
            image.pixels[i][int(c)] = float(code) / maximum;
        }
    }
    for (auto& [key, value] : job.text) stored.file.metadata.set(key, std::move(value));
    return stored;
}

}  // namespace eclair
