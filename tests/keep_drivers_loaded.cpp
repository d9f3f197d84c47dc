// keep_drivers_loaded.cpp — linked into the sanitized test binaries only (ECLAIR_SANITIZE): maps
// lavapipe for good before the Vulkan loader opens it. LeakSanitizer looks for leaks at exit,
// after the loader has closed its drivers: a block that lavapipe keeps for the process's life (128
// bytes from a realloc, seen with Mesa 22.3.6-1+deb12u2) is then pointed to only from the unmapped
// driver's data and reported as a leak from "<unknown module>", which no module suppression in
// scripts/lsan.supp can match. With the driver kept mapped its data is scanned and the block is
// reachable, as it really is: no report, and nothing suppressed for it. The validation layer
// likewise: with synchronization validation on it keeps blocks for the process's life that were
// reported from "<unknown module>" once the loader had closed it; kept mapped, its frames are
// named and scripts/lsan.supp's line for it applies.
#include <dlfcn.h>

namespace {

[[maybe_unused]] const bool kLavapipeKept = [] {
    // Absent (no lavapipe installed): nothing to keep.
    return dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
}();

[[maybe_unused]] const bool kValidationLayerKept = [] {
    return dlopen("libVkLayer_khronos_validation.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
}();

}  // namespace
