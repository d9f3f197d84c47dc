// install_test.cpp — `cmake --install` places both executables, their man pages and their bash
// completions; the installed binary runs, the man page renders and the completion completes.
#include <filesystem>

#include <gtest/gtest.h>

#include "binary_runner.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;
using Install = test::ScratchFolderTest;

// What bash completes for the words typed so far (the last one being completed).
std::string completions(const fs::path& script, const std::string& program, const std::string& words) {
    const std::string command = "bash -c 'source " + script.string() + "; COMP_WORDS=(" + program + " " + words +
                                "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); [[ \"" + words +
                                "\" == *\" \" ]] && { COMP_WORDS+=(\"\"); COMP_CWORD=$((COMP_CWORD + 1)); }; " +
                                "_" + (program == "eclair" ? std::string("eclair") : std::string("eclair_lab")) +
                                "; echo \"${COMPREPLY[*]}\"'";
    return test::runBinary(command, "", "").output;
}

TEST_F(Install, PlacesBinariesManPagesAndCompletions) {
    const fs::path prefix = dir_ / "prefix";
    test::RunResult r = test::runBinary(CMAKE_COMMAND, "--install " + std::string(ECLAIR_BUILD_DIR) + " --prefix " + prefix.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* program : {"eclair", "eclair-lab"}) {
        const fs::path binary = prefix / "bin" / program;
        const fs::path man = prefix / "share/man/man1" / (std::string(program) + ".1");
        const fs::path completion = prefix / "share/bash-completion/completions" / program;
        ASSERT_TRUE(fs::exists(binary)) << binary;
        ASSERT_TRUE(fs::exists(man)) << man;
        ASSERT_TRUE(fs::exists(completion)) << completion;
        r = test::runBinary(binary.string(), "--version", "VK_DRIVER_FILES=/nonexistent.json");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        const std::string page = read(man.string());
        EXPECT_NE(page.find(".TH \"" + std::string(program == std::string("eclair") ? "ECLAIR" : "ECLAIR-LAB") + "\" \"1\""),
                  std::string::npos) << page;
        EXPECT_NE(page.find(".SH COMMANDS"), std::string::npos) << page;
        EXPECT_NE(page.find(".SH \"EXIT STATUS\""), std::string::npos) << page;
        // man renders it without warnings.
        r = test::runBinary("man", "--warnings -l " + man.string() + " >/dev/null", "MANWIDTH=100");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(r.output, "") << "man's warnings";
    }
    const std::string page = read("prefix/share/man/man1/eclair.1");
    for (const char* option : {"\\fB\\-\\-spp\\fR \\fIN\\fR", "\\fB\\-\\-stats\\-json\\fR \\fIPATH\\fR", "\\fB\\-\\-max\\-rmse\\fR"}) {
        EXPECT_NE(page.find(option), std::string::npos) << option;
    }
    const fs::path script = prefix / "share/bash-completion/completions/eclair";
    EXPECT_EQ(completions(script, "eclair", "rend"), "render\n");
    EXPECT_EQ(completions(script, "eclair", "render x.json --backend "), "vulkan cpu\n");
    EXPECT_EQ(completions(script, "eclair", "render x.json --aa a"), "adaptive\n");
    EXPECT_EQ(completions(script, "eclair", "render x.json --max-"), "--max-depth --max-spp\n");
    EXPECT_EQ(completions(script, "eclair", "compare a.png b.png --max"), "--max-rmse\n");
    EXPECT_EQ(completions(prefix / "share/bash-completion/completions/eclair-lab", "eclair-lab", "stability --cpu"),
              "--cpu-only\n");
}

}  // namespace
}  // namespace eclair
