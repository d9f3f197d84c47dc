// merge_command.h — `eclair merge PIECES... -o OUT`: the pieces of a farm render (--crop,
// --tile K/N; float EXR or PFM, with their position in metadata) put together into the full image, after
// checking that they come from the same scene, settings and full size, and that they cover
// every pixel exactly once.
#pragma once

#include <string>
#include <vector>

#include "scene/image.h"

namespace eclair {

struct MergeOptions {
    std::vector<std::string> piecePaths;
    std::string outputPath;
};

// The full image from the pieces. Throws SceneError naming the piece files when one cannot be
// read, carries no position, differs from the first in scene, settings or full size, does not
// match its window's size, overlaps another, or when pixels are left uncovered.
Image mergePieces(const std::vector<std::string>& piecePaths);

// Writes the merged image to options.outputPath atomically; returns the exit status (0).
int runMerge(const MergeOptions& options);

}  // namespace eclair
