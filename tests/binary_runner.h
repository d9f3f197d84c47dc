// binary_runner.h — running the eclair and eclair-lab binaries from tests, and a scratch folder
// per test for their files.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace eclair::test {

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr, interleaved as written
    std::string out;     // stdout alone (runSplit only)
    std::string err;     // stderr alone (runSplit only)
};

// `environment` is prefixed to the command line ("VAR=value", or "cd DIR &&").
RunResult runBinary(const std::string& binary, const std::string& arguments, const std::string& environment = "");
// As runBinary, with stdout and stderr kept apart.
RunResult runBinarySplit(const std::string& binary, const std::string& arguments, const std::string& environment = "");

// The product, eclair.
inline RunResult run(const std::string& arguments, const std::string& environment = "") {
    return runBinary(ECLAIR_BINARY, arguments, environment);
}
// The lab, eclair-lab: benchmarks and the stability suite.
inline RunResult runLab(const std::string& arguments, const std::string& environment = "") {
    return runBinary(ECLAIR_LAB_BINARY, arguments, environment);
}

// A fresh folder under the system's temporary folder for each test, removed afterwards.
class ScratchFolderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const;
    // A file's whole text ("" if it cannot be read): `name` in the folder, or an absolute path.
    std::string read(const std::string& name) const;
    bool folderHoldsOnly(std::size_t count) const;
    std::filesystem::path dir_;
};

}  // namespace eclair::test
