// text_file_test.cpp — the readers open regular files only, refuse files over the size limit
// before reading them, agree on line endings, and never lose message text to a control byte.
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

class TextFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("eclair_text_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // The message readTextFile throws for `file`, or "" when it reads it.
    static std::string errorReading(const std::string& file) {
        try {
            readTextFile(file, "scene file");
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
};

TEST_F(TextFile, DirectoryIsRefusedByName) {
    fs::create_directories(path("scene.json"));
    EXPECT_EQ(errorReading(path("scene.json")), path("scene.json") + ": cannot read scene file: is a directory");
}

TEST_F(TextFile, FifoIsRefusedWithoutWaitingForAWriter) {
    ASSERT_EQ(::mkfifo(path("pipe.json").c_str(), 0600), 0);
    // Opened for reading the usual way this would block until a writer came; nobody will.
    EXPECT_EQ(errorReading(path("pipe.json")), path("pipe.json") + ": cannot read scene file: is not a regular file");
    EXPECT_EQ(errorReading("/dev/null"), "/dev/null: cannot read scene file: is not a regular file");
}

TEST_F(TextFile, FileOverTheLimitIsRefusedBeforeReading) {
    // Sparse: the size is there, the bytes are not, so only a size check can refuse it.
    const std::string big = path("big.json");
    std::ofstream(big).close();
    fs::resize_file(big, kMaxInputFileBytes + 1);
    EXPECT_EQ(errorReading(big), big + ": scene file is larger than the limit of 1073741824 bytes (1 GiB)");
    fs::resize_file(big, 3);
    EXPECT_EQ(readTextFile(big, "scene file"), std::string(3, '\0'));
}

TEST_F(TextFile, FilesThatReportSizeZeroAreReadToTheEnd) {
    const std::string status = readTextFile("/proc/self/status", "status file");
    EXPECT_NE(status.find("Name:"), std::string::npos);
}

TEST_F(TextFile, MissingFileNamesThePathAndTheReason) {
    EXPECT_EQ(errorReading(path("none.json")), path("none.json") + ": cannot open scene file: No such file or directory");
}

TEST(TextLines, NewlineCrLfAndLoneCrEachEndOneLine) {
    std::vector<std::pair<std::string, int>> lines;
    forEachLine("a\nb\r\nc\rd\n\re", [&](std::string_view line, int n) { lines.emplace_back(line, n); });
    const std::vector<std::pair<std::string, int>> expected{{"a", 1}, {"b", 2}, {"c", 3}, {"d", 4}, {"", 5}, {"e", 6}};
    EXPECT_EQ(lines, expected);
}

TEST(TextLines, WordsSplitAtEveryKindOfWhitespace) {
    const std::vector<std::string_view> words = splitWords("v\f0\t0\v1  ");
    EXPECT_EQ(words, (std::vector<std::string_view>{"v", "0", "0", "1"}));
    EXPECT_EQ(trimmed(" \t name with spaces \f"), "name with spaces");
}

TEST(SceneErrorText, ControlBytesAreEscapedAndNothingAfterANulIsLost) {
    const SceneError e(std::string("a.nff:3: bad token \"x\0y\r\"", 25) + " (end)");
    EXPECT_STREQ(e.what(), "a.nff:3: bad token \"x\\x00y\\x0d\" (end)");
    EXPECT_EQ(escapeControlBytes(e.what()), e.what()) << "escaping twice changes nothing";
    EXPECT_EQ(escapeControlBytes("caf\xc3\xa9"), "caf\xc3\xa9") << "UTF-8 stays as it is";
}

TEST_F(TextFile, NulBytesInASceneFileAreNamedNotTruncated) {
    const std::string scene = path("nul.json");
    // A key with an escaped NUL: the reader's own message quotes it.
    std::ofstream(scene) << R"({"materials": {"a\u0000b": {"kx": 1}}})";
    try {
        loadScene(scene);
        FAIL() << "expected SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("a\\x00b"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace eclair
