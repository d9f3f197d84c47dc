// lavapipe_threads.h — how many worker threads lavapipe (Mesa's llvmpipe) runs compute on.
//
// llvmpipe reads LP_NUM_THREADS when its device is created (unset: one worker per hardware
// thread, at most kLavapipeMaxThreads) and hands each worker one contiguous run of a dispatch's
// workgroups, n / workers each (Mesa 22.3's compute thread pool). A worker whose run holds more
// of the scene finishes later while the others wait for the dispatch to end. With more workers
// than hardware threads the kernel's scheduler shares the cores among the runs still going,
// which evens that out: on the project's 2-vCPU machine the workers were busy 81-88 % of a
// render with 2 and 89-92 % with 4 or 8 (docs/performance.md, "Session 18"). So where
// LP_NUM_THREADS is unset, Eclair sets it to kLavapipeWorkersPerThread workers per hardware
// thread before its first Vulkan instance; a value the user set is left alone. Other drivers
// do not read the variable.
#pragma once

#include <optional>
#include <string>

namespace eclair {

inline constexpr unsigned kLavapipeWorkersPerThread = 2;
inline constexpr unsigned kLavapipeMaxThreads = 32;  // Mesa 22.3's LP_MAX_THREADS: llvmpipe clamps to it

// The LP_NUM_THREADS value to set, given the variable's current value (null: unset) and the
// hardware threads (0: unknown): none where it is set or the count is unknown, else
// kLavapipeWorkersPerThread per hardware thread, at most kLavapipeMaxThreads.
std::optional<std::string> lavapipeThreadsToSet(const char* current, unsigned hardwareThreads);

// Sets LP_NUM_THREADS as lavapipeThreadsToSet says for this machine, once per process. eclair and
// eclair-lab call it first thing in main, before any thread starts (setenv is not safe while
// another thread may read the environment), and VulkanContext before every instance it creates
// (for other users of the library), so before llvmpipe reads the variable.
void chooseLavapipeThreads();

// The workers llvmpipe takes where LP_NUM_THREADS is unset: one per hardware thread (none, the
// dispatching thread alone, on a machine of one), at most kLavapipeMaxThreads.
unsigned lavapipeDefaultThreads(unsigned hardwareThreads);

// The worker threads llvmpipe is given by LP_NUM_THREADS's `value` (null: unset), read as llvmpipe
// reads it (strtoll in base 0, clamped to kLavapipeMaxThreads; 0: the dispatching thread runs
// every workgroup itself); none where it is unset or starts with no number (llvmpipe then takes
// one per hardware thread).
std::optional<unsigned> lavapipeThreads(const char* value);

}  // namespace eclair
