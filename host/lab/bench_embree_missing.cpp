// bench-embree in a build without Embree 3 (CMake's find_package(embree 3) found none): says so.
#include <cstdio>

#include "lab/bench_embree.h"

namespace eclair {

int runEmbreeBench(const EmbreeBenchOptions&) {
    std::printf("eclair-lab bench-embree: this eclair-lab was built without Embree 3 (install libembree-dev and "
                "configure again); nothing measured\n");
    return 0;
}

}  // namespace eclair
