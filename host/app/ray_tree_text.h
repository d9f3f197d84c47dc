// ray_tree_text.h — `eclair explain`'s three ways of showing a ray tree: indented text, JSON for
// tools, and an SVG drawing (nodes as boxes, rays as labelled edges).
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "scene/ray_tree.h"
#include "scene/ray_tree_comparison.h"

namespace eclair {

// The tree as indented text, one block per node, every term on its own line.
std::string rayTreeText(const ExplainedSample& sample);

// The tree as JSON: the text's values under snake_case keys, children nested.
nlohmann::json rayTreeJson(const ExplainedSample& sample);

// The GPU's values beside the CPU's, node by node, with their difference (text and JSON);
// `device` names the Vulkan device.
std::string rayTreeComparisonText(const RayTreeComparison& comparison, const std::string& device);
nlohmann::json rayTreeComparisonJson(const RayTreeComparison& comparison, const std::string& device);

// The tree drawn as an SVG document.
std::string rayTreeSvg(const ExplainedSample& sample);

}  // namespace eclair
