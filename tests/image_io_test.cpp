// image_io_test.cpp — PFM and PNG encoding, and atomic writes.
#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "io/image_io.h"
#include "scene/errors.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

fs::path scratchFolder(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("eclair_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

TEST(ImageIo, PfmRoundTripsLinearUnclampedFloats) {
    Image image(3, 2);
    image.at(0, 0) = {1.5f, -0.25f, 1e-6f};  // top-left, unclamped
    image.at(2, 1) = {0.1f, 0.2f, 0.3f};     // bottom-right
    Image back = decodePfm(encodePfm(image), "test");
    ASSERT_EQ(back.width, 3);
    ASSERT_EQ(back.height, 2);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST(ImageIo, PfmStoresTheBottomRowFirst) {
    Image image(1, 2);
    image.at(0, 0) = {1, 1, 1};  // top
    image.at(0, 1) = {2, 2, 2};  // bottom
    std::vector<std::uint8_t> bytes = encodePfm(image);
    std::string header = "PF\n1 2\n-1.0\n";
    ASSERT_EQ(std::string(bytes.begin(), bytes.begin() + static_cast<long>(header.size())), header);
    float first;
    std::memcpy(&first, bytes.data() + header.size(), 4);
    EXPECT_EQ(first, 2.0f);
}

TEST(ImageIo, SrgbEncodingClampsAndUsesThePiecewiseCurve) {
    EXPECT_EQ(encodeSrgb8(0.0f), 0);
    EXPECT_EQ(encodeSrgb8(-1.0f), 0);
    EXPECT_EQ(encodeSrgb8(std::nanf("")), 0);
    EXPECT_EQ(encodeSrgb8(1.0f), 255);
    EXPECT_EQ(encodeSrgb8(7.0f), 255);
    EXPECT_EQ(encodeSrgb8(0.5f), 188);            // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
    EXPECT_NEAR(linearToSrgb(0.002f), 0.02584f, 1e-6f);  // linear segment
}

TEST(ImageIo, FormatFollowsTheExtension) {
    EXPECT_EQ(imageFormatFor("a.PNG"), ImageFormat::Png);
    EXPECT_EQ(imageFormatFor("dir/b.pfm"), ImageFormat::Pfm);
    EXPECT_THROW(imageFormatFor("c.jpg"), SceneError);
    EXPECT_THROW(imageFormatFor("noextension"), SceneError);
}

TEST(ImageIo, WritesAtomicallyAndLeavesNoTemporaryFiles) {
    fs::path dir = scratchFolder("atomic");
    Image image(4, 4);
    writeImage((dir / "out.png").string(), image);
    writeImage((dir / "out.pfm").string(), image);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"out.pfm", "out.png"}));
    EXPECT_EQ(readPfm((dir / "out.pfm").string()).width, 4);
    fs::remove_all(dir);
}

TEST(ImageIo, UnwritableFolderIsAClearError) {
    try {
        writeImage("/no/such/folder/out.png", Image(1, 1));
        FAIL() << "expected SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/no/such/folder/out.png: cannot create output file"),
                  std::string::npos) << e.what();
    }
}

// Ends a forked child with `signal` while writeFileAtomically has half of 1 MB in its temporary
// file; the folder must then hold nothing.
void expectSignalLeavesNoTemporaryFile(int signal) {
    fs::path dir = scratchFolder("signal" + std::to_string(signal));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        writeFileAtomically((dir / "out.pfm").string(), std::vector<std::uint8_t>(1 << 20, 7),
                            [signal] { ::raise(signal); });
        ::_exit(0);  // not reached: the signal ends the child
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "status " << status;
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
    fs::remove_all(dir);
}

TEST(ImageIo, SigintOrSigtermDuringAWriteRemovesTheTemporaryFile) {
    expectSignalLeavesNoTemporaryFile(SIGINT);
    expectSignalLeavesNoTemporaryFile(SIGTERM);
}

TEST(ImageIo, SignalHandlersAreRestoredAfterTheWrite) {
    fs::path dir = scratchFolder("handlers");
    struct sigaction before {};
    ::sigaction(SIGTERM, nullptr, &before);
    writeFileAtomically((dir / "a.pfm").string(), {1, 2, 3});
    struct sigaction after {};
    ::sigaction(SIGTERM, nullptr, &after);
    EXPECT_EQ(before.sa_handler, after.sa_handler);
    fs::remove_all(dir);
}

TEST(ImageIo, PfmHeaderWithAHugeSizeIsTruncatedNotAnAllocation) {
    // 12 * 2147380029 * 715862424 bytes wrap around 2^64 to 11936: a size check in bytes would
    // pass these 12000 bytes and allocate the image.
    const std::string header = "PF\n2147380029 715862424\n-1.0\n";
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    bytes.resize(bytes.size() + 12000);
    try {
        decodePfm(bytes, "big.pfm");
        FAIL() << "expected SceneError";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "big.pfm: truncated PFM data");
    }
}

}  // namespace
}  // namespace eclair
