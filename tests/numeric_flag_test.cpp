// numeric_flag_test.cpp — every integer and number flag of eclair and eclair-lab (issue 12):
// negative, zero, out of range, overflowing 32 and 64 bits or a double (1e400), NaN, infinity,
// a fraction for an integer and trailing characters are refused before any work, with
// "<program>: error: <flag>: expected <the accepted range>, got '<value>'" and exit status 1.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binary_runner.h"
#include "test_support.h"

namespace eclair {
namespace {

using test::RunResult;

// One flag: how to reach it and what it accepts.
struct NumericFlag {
    bool lab;                 // eclair-lab rather than eclair
    std::string command;      // the command and what it needs besides the flag
    std::string flag;
    std::string accepted;     // as the error states it
    std::vector<std::string> refused;  // values of its own range's edges
};

// Refused by every flag: overflowing 64 bits and a double, NaN, infinity, trailing characters.
const std::vector<std::string> kRefusedEverywhere = {"18446744073709551616", "-18446744073709551617", "1e400", "nan",
                                                     "NaN", "-nan", "inf", "-inf", "7abc", "7 ", " ", "0x10", "1,5"};

std::vector<NumericFlag> everyNumericFlag() {
    const std::string render = "render x.json";
    const std::string explain = "explain x.json --pixel 0,0";
    const std::string integer = "an integer in ";
    const std::vector<std::string> size = {"0", "-1", "16385", "2147483648", "1.5"};
    std::vector<NumericFlag> flags = {
        {false, render, "--width", integer + "[1, 16384]", size},
        {false, render, "--height", integer + "[1, 16384]", size},
        {false, render, "--bit-depth", "8, 16 or 32", {"0", "-8", "24", "4294967304", "8.0"}},
        {false, render, "--exposure", "a number in [-64, 64]", {"-64.5", "65", "2147483648"}},
        {false, render, "--scale", "a number in [0.0001, 16]", {"0", "-1", "16.01", "2147483648"}},
        {false, render, "--max-depth", integer + "[0, 64]", {"-1", "65", "2147483648", "4294967296", "2.5"}},
        {false, render, "--spp", integer + "[1, 4096]", {"0", "-1", "4097", "2147483648", "4294967297", "1.5"}},
        {false, render, "--threshold", "a number in (0, 1]", {"0", "-0.5", "1.01", "2147483648"}},
        {false, render, "--base-spp", "1, 2 or 4", {"0", "-1", "3", "8", "4294967298", "2.0"}},
        {false, render, "--max-spp", "a power of 2 in [2, 1024]", {"0", "-2", "1", "48", "2048", "2147483648", "32.0"}},
        {false, render, "--sweep-ups", integer + "[0, 2]", {"-1", "3", "2147483648", "1.5"}},
        {false, render, "--seed", integer + "[0, 4294967295]", {"-1", "4294967296", "1.5"}},
        {false, render + " --backend cpu", "--threads", integer + "[0, 1024]", {"-1", "1025", "4294967296", "2.5"}},
        {false, explain, "--sample", integer + "[0, 4095]", {"-1", "4096", "2147483648", "0.5"}},
        {false, explain, "--max-depth", integer + "[0, 64]", {"-1", "65", "2147483648"}},
        {false, explain + " --aa uniform", "--spp", integer + "[1, 4096]", {"0", "-1", "4097", "2147483648"}},
        {false, explain + " --aa uniform", "--seed", integer + "[0, 4294967295]", {"-1", "4294967296"}},
        {false, "explain x.json --pixel", "", integer + "[0, 16383]", {"-1", "16384", "2147483648", "0.5"}},
        {false, "compare a.png b.png", "--max-rmse", "a finite number >= 0", {"-1", "-0.001"}},
    };
    const std::string labSize = "an integer in [1, 16384]";
    for (const std::string command : {"bench x.json", "bench-scenes x.json", "bench-counts x.json"}) {
        flags.push_back({true, command, "--width", labSize, size});
        flags.push_back({true, command, "--height", labSize, size});
    }
    for (const std::string command : {"bench x.json", "bench-scenes x.json", "bench-gpu", "bench-startup x.json"}) {
        flags.push_back({true, command, "--repeat", integer + "[1, 100]", {"0", "-1", "101", "2147483648", "1.5"}});
    }
    for (const std::string command : {"bench x.json", "bench-scenes x.json", "bench-gpu"}) {
        flags.push_back({true, command, "--threads", integer + "[0, 1024]", {"-1", "1025", "4294967296"}});
    }
    flags.push_back({true, "bench-aa x.json", "--repeat", integer + "[1, 20]", {"0", "-1", "21", "2147483648"}});
    flags.push_back({true, "bench-aa x.json", "--width", integer + "[8, 4096]", {"0", "7", "-8", "4097", "2147483648"}});
    flags.push_back({true, "bench-aa x.json", "--height", integer + "[8, 4096]", {"0", "7", "-8", "4097", "2147483648"}});
    flags.push_back({true, "bench-aa x.json", "--reference-spp", integer + "[16, 4096]", {"0", "15", "-16", "4097", "2147483648"}});
    flags.push_back({true, "bench-gpu", "--generated-triangles", integer + "[0, 20000000]", {"-1", "20000001", "4294967296", "1e6"}});
    flags.push_back({true, "bench-gpu", "--tiles", integer + "[8, 4096]", {"0", "7", "-8", "4097", "4294967304"}});
    flags.push_back({true, "bench-gpu", "--crop", integer + "[1, 1024]", {"0", "-1", "1025", "2147483648"}});
    flags.push_back({true, "bench-gpu", "--coherence", integer + "[0, 127]", {"-1", "128", "4294967300", "1.5"}});
    flags.push_back({true, "bench-embree x.obj", "--coherence", integer + "[0, 127]", {"-1", "128", "4294967300", "1.5"}});
    flags.push_back({true, "bench-gpu", "--sizes", "WxH, each an integer in [1, 16384]",
                     {"0x10", "10x0", "-1x10", "16385x10", "4294967297x10", "10x10x", "10x", "x10", "10X10", "10x1.5"}});
    return flags;
}

// `--flag=value` (so that a value starting with '-' is not read as an option), quoted for the shell.
std::string withValue(const NumericFlag& f, const std::string& value) {
    return f.command + " '" + (f.flag.empty() ? "0," + value : f.flag + "=" + value) + "'";
}

TEST(NumericFlags, EveryBadValueIsRefusedNamingTheFlagAndTheAcceptedRange) {
    int checked = 0;
    for (const NumericFlag& f : everyNumericFlag()) {
        std::vector<std::string> values = f.refused;
        if (f.flag != "--sizes") values.insert(values.end(), kRefusedEverywhere.begin(), kRefusedEverywhere.end());
        for (const std::string& value : values) {
            if (f.flag.empty() && value == "1,5") continue;  // --pixel 0,1,5: three values, not a bad one
            if (f.flag == "--max-rmse" && value == "18446744073709551616") continue;  // 1.8e19: an RMSE bound it takes
            const std::string arguments = withValue(f, value);
            SCOPED_TRACE((f.lab ? "eclair-lab " : "eclair ") + arguments);
            const RunResult r = f.lab ? test::runLab(arguments) : test::run(arguments);
            const std::string program = f.lab ? "eclair-lab" : "eclair";
            const std::string flag = f.flag.empty() ? "--pixel" : f.flag;
            EXPECT_EQ(r.exitCode, 1) << r.output;
            EXPECT_EQ(r.output.rfind(program + ": error: " + flag + ": expected " + f.accepted + ", got '" + value + "'", 0), 0u)
                << r.output;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

// The flags whose text holds several numbers, read after the command line (a tile or a piece, a
// crop window, adaptive settings): the same values refused, naming the flag, the value and the
// form it takes, before any rendering.
TEST(NumericFlags, EveryBadListValueIsRefusedNamingTheFlagAndItsForm) {
    const std::string scene = test::sourcePath("scenes/features/transparent_shadows.json");
    struct ListFlag {
        bool lab;
        std::string command, flag, form;
        std::vector<std::string> refused;
    };
    const std::vector<ListFlag> flags = {
        {false, "render x.json", "--tile", "a tile side must be 8 to 4096 pixels (or K/N, a piece)",
         {"0", "-8", "7", "4097", "2147483648", "18446744073709551616", "1e400", "nan", "64abc", "64 ", "1.5"}},
        {false, "render x.json", "--tile", "piece K/N needs integers 1 <= K <= N <= 16384",
         {"0/2", "3/2", "-1/2", "1/0", "1/16385", "1/2147483648", "1/18446744073709551616", "1/nan", "1/2x", "1.0/2"}},
        {false, "render " + scene + " -o /nonexistent/x.exr", "--crop", "expected four integers x0,y0,x1,y1",
         {"0,0,4", "0,0,4,4,4", "0,0,4,nan", "0,0,4,2147483648", "0,0,4,18446744073709551616", "0,0,4,1e400", "0,0,4,4x",
          "0,0,4,4.0", "a,0,4,4"}},
        {false, "render " + scene + " -o /nonexistent/x.exr", "--crop", "x0 and y0 must be >= 0", {"-1,0,4,4", "0,-1,4,4"}},
        {true, "bench-aa " + scene, "--adaptive", "expected BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]], integers, INVERSE in [1, 1048576], DENSE 0 or 1, LANES 1 to 64, STEP 0 or 1, THIN 0 or 1",
         {"2:0:32", "2:-32:32", "2:32", "2:32:32:2:2", "2:32:32:2:-1", "2:32:32:2:1:0", "2:32:32:2:1x", "2:32:32:2:1:8:2", "2:32:32:2:1:8:1:2", "2:32:32:2:1:8:1:1:1", "2:2147483648:32", "2:18446744073709551616:32", "2:1e400:32",
          "2:nan:32", "2:32:32x", "2:32.5:32", "-2:32:32"}},
        {true, "bench-embree " + test::sourcePath("scenes/meshes/icosphere.obj"), "--bvh",
         "expected TRAV:INT:LEAF, costs in [0.01, 100] and a leaf size in [1, 16]",
         {"1:1", "1:1:8:8", "0:1:8", "1:1e3:8", "nan:1:8", "1:inf:8", "1:1:0", "1:1:17", "1:1:8.5", "1:1:8x", "x:1:8",
          "1:1:18446744073709551616", "1e400:1:8"}},
    };
    int checked = 0;
    for (const ListFlag& f : flags) {
        for (const std::string& value : f.refused) {
            const std::string arguments = f.command + " '" + f.flag + "=" + value + "'";
            SCOPED_TRACE((f.lab ? "eclair-lab " : "eclair ") + arguments);
            const RunResult r = f.lab ? test::runLab(arguments) : test::run(arguments);
            const std::string program = f.lab ? "eclair-lab" : "eclair";
            const std::string quoted = f.flag == "--adaptive" || f.flag == "--bvh" ? "\"" + value + "\"" : value;
            EXPECT_EQ(r.exitCode, 1) << r.output;
            EXPECT_EQ(r.output.rfind(program + ": error: " + f.flag + " " + quoted + ": " + f.form, 0), 0u) << r.output;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 62);
}

}  // namespace
}  // namespace eclair
