// text_file.h — reads a whole input file for the scene readers, with errors that name it, and
// the line splitting and number parsing the text readers share.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace eclair {

// The largest file any reader opens (docs/scene-format.md, "Limits"): 1 GiB.
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t(1) << 30;

// The most bytes one load reads, all its files together (docs/scene-format.md, "Limits"): 4 GiB.
// Without it 1024 files of 1 GiB each (kMaxSceneFiles, io/scene_loader.h) would be 1 TiB.
inline constexpr std::uint64_t kMaxLoadBytes = std::uint64_t(4) << 30;

// What one load has read so far, against its limit (kMaxLoadBytes unless a test says otherwise).
struct ReadBudget {
    std::uint64_t limit = kMaxLoadBytes;
    std::uint64_t used = 0;
};

// The bytes of the regular file at `path` ("scene file", "material file" as `what` in messages).
// Throws SceneError naming the path when it cannot be opened, is a directory, is not a regular
// file (a FIFO, a device: never opened for reading, so never waited on), is larger than
// kMaxInputFileBytes (checked before reading), or fails to read. With a `budget`, the file's size
// is also checked against what the load has left before reading (and again as it is read, should
// it grow), and added to `budget->used`.
std::string readTextFile(const std::string& path, const std::string& what, ReadBudget* budget = nullptr);

// Calls `line(text, number)` for each line of `text`, numbered from 1, without its terminator.
// A line ends at "\n", "\r\n" or a lone "\r" (old Mac files), so every reader that uses this
// agrees on what a line is.
void forEachLine(std::string_view text, const std::function<void(std::string_view, int)>& line);

// std::isspace in the C locale, without the call: space, \t, \n, \v, \f, \r.
inline bool isWordSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// The words of `line`, split at whitespace (std::isspace in the C locale: space, \t, \v, \f).
std::vector<std::string_view> splitWords(std::string_view line);
// The same into `words` (cleared first), reusing its storage: no allocation per line.
void splitWords(std::string_view line, std::vector<std::string_view>& words);

// `text` without leading and trailing whitespace.
std::string_view trimmed(std::string_view text);

// The whole of `token` as a decimal number (a leading '+' allowed; "nan" and "inf" parse, so
// callers check finiteness); false when any character is left over.
bool parseNumber(std::string_view token, double& value);

// `value` as a short message would show it: %g, 6 significant digits ("1e+06", "0.5").
std::string formatNumber(double value);

}  // namespace eclair
