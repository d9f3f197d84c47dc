// bench_spd.h — `eclair-lab bench-spd`: every SPD scene of a folder end to end (process start to
// image written) with `eclair render` and with POV-Ray 3.7 (`+WT2 -A`) on the scene's .pov file,
// alternated, best of N with the spread; per scene both times, their ratio, Mrays/s and the
// GPU-vs-CPU-reference error of Eclair's image; the geometric mean of the ratios.
#pragma once

#include <string>

namespace eclair {

struct SpdBenchOptions {
    std::string dir;     // *.nff, in name order
    std::string povDir;  // NAME.pov for NAME.nff; default DIR/pov
    int repeat = 3;
    int width = 512;
    int height = 512;
    std::string device;  // for the error's in-process render
    std::string eclair;  // the eclair binary timed; default: the one beside eclair-lab
    std::string baseline;  // another eclair binary timed alternately beside it (before a change), or none
};

int runSpdBench(const SpdBenchOptions& options);

}  // namespace eclair
