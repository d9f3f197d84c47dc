#include "vulkan/lavapipe_threads.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace eclair {

std::optional<std::string> lavapipeThreadsToSet(const char* current, unsigned hardwareThreads) {
    if (current != nullptr || hardwareThreads == 0) return std::nullopt;
    return std::to_string(std::min(kLavapipeWorkersPerThread * hardwareThreads, kLavapipeMaxThreads));
}

void chooseLavapipeThreads() {
    static std::once_flag once;
    std::call_once(once, [] {
        const std::optional<std::string> value =
            lavapipeThreadsToSet(std::getenv("LP_NUM_THREADS"), std::thread::hardware_concurrency());
        if (value) setenv("LP_NUM_THREADS", value->c_str(), 0);
    });
}

unsigned lavapipeDefaultThreads(unsigned hardwareThreads) {
    return hardwareThreads > 1 ? std::min(hardwareThreads, kLavapipeMaxThreads) : 0u;
}

std::optional<unsigned> lavapipeThreads(const char* value) {
    if (value == nullptr) return std::nullopt;
    // As Mesa's debug_get_num_option reads it: strtoll in base 0, the default where no digit was
    // read; llvmpipe keeps it unsigned and clamps it to LP_MAX_THREADS (a negative one wraps).
    char* end = nullptr;
    const long long n = std::strtoll(value, &end, 0);
    if (end == value) return std::nullopt;
    if (n < 0 || n > (long long)kLavapipeMaxThreads) return kLavapipeMaxThreads;
    return unsigned(n);
}

}  // namespace eclair
