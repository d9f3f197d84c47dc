#include "binary_runner.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace eclair::test {
namespace {

namespace fs = std::filesystem;

RunResult runCommand(const std::string& command) {
    RunResult r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
    int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace

RunResult runBinary(const std::string& binary, const std::string& arguments, const std::string& environment) {
    return runCommand(environment + " " + binary + " " + arguments + " 2>&1");
}

RunResult runBinarySplit(const std::string& binary, const std::string& arguments, const std::string& environment) {
    static int calls = 0;
    const fs::path errors = fs::temp_directory_path() /
                            ("eclair_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".txt");
    RunResult r = runCommand(environment + " " + binary + " " + arguments + " 2>" + errors.string());
    r.out = r.output;
    std::ifstream in(errors);
    r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    r.output = r.out + r.err;
    fs::remove(errors);
    return r;
}

void ScratchFolderTest::SetUp() {
    dir_ = fs::temp_directory_path() / ("eclair_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
}

void ScratchFolderTest::TearDown() { fs::remove_all(dir_); }

std::string ScratchFolderTest::write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
}

std::string ScratchFolderTest::read(const std::string& name) const {
    std::ifstream in(path(name), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool ScratchFolderTest::folderHoldsOnly(std::size_t count) const {
    return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()) == long(count);
}

}  // namespace eclair::test
