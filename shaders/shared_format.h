// shared_format.h — what lets one header be read by both g++ and glslangValidator: in C++ a
// format header's contents (between ECLAIR_FORMAT_BEGIN and ECLAIR_FORMAT_END) live in namespace
// gpu, `uint` is std::uint32_t, and constants and functions are inline constexpr; in GLSL they
// are plain.
#ifndef ECLAIR_SHARED_FORMAT_H
#define ECLAIR_SHARED_FORMAT_H

#ifdef __cplusplus
#include <cstdint>
namespace gpu {
using uint = std::uint32_t;
}  // namespace gpu
#define ECLAIR_FORMAT_BEGIN namespace gpu {
#define ECLAIR_FORMAT_END }
#define ECLAIR_CONST inline constexpr
#define ECLAIR_FUNCTION inline constexpr
#else
#define ECLAIR_FORMAT_BEGIN
#define ECLAIR_FORMAT_END
#define ECLAIR_CONST const
#define ECLAIR_FUNCTION
#endif

#endif  // ECLAIR_SHARED_FORMAT_H
