// timed_process.h — runs a program as a child process with its output discarded and measures
// its wall-clock time, process start to exit (the benchmarks' end-to-end timings).
#pragma once

#include <string>
#include <vector>

namespace eclair {

struct ProcessRun {
    double seconds = 0.0;
    int exitStatus = 0;  // 127 when the program could not be started; 128 + signal when killed
};

// argv[0] is looked up on PATH unless it holds a '/'.
ProcessRun runTimedProcess(const std::vector<std::string>& argv);

// Whether `program` is an executable file on PATH.
bool programOnPath(const std::string& program);

}  // namespace eclair
