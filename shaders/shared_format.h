// shared_format.h — what lets one header be read by both g++ and glslangValidator: in C++ the
// shared formats live in namespace gpu (opened by each header under #ifdef __cplusplus), `uint`
// is std::uint32_t, and constants and functions are inline constexpr; in GLSL they are plain.
#ifndef ECLAIR_SHARED_FORMAT_H
#define ECLAIR_SHARED_FORMAT_H

#ifdef __cplusplus
#include <cstdint>
namespace gpu {
using uint = std::uint32_t;
}  // namespace gpu
#define ECLAIR_CONST inline constexpr
#define ECLAIR_FUNCTION inline constexpr
#else
#define ECLAIR_CONST const
#define ECLAIR_FUNCTION
#endif

#endif  // ECLAIR_SHARED_FORMAT_H
