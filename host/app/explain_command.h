// explain_command.h — `eclair explain SCENE --pixel X,Y`: one pixel sample's ray tree with every
// term of the illumination model, as text, JSON (--json) or an SVG drawing (--svg), from the
// CPU reference, with the Vulkan kernel's own values beside it where a device is present.
#pragma once

#include "app/cli_options.h"
#include "scene/ray_tree.h"
#include "scene/scene.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

// The explained sample of `options` in `scene` (overrides already applied). Throws SceneError
// for a pixel outside the image or a sample the scene's antialiasing does not take.
ExplainedSample explainPixel(const Scene& scene, const ExplainOptions& options);

// The ray tree the Vulkan kernel traces for the sample of `options` (the pixel centre without
// --sample), recorded on `context`'s device. Throws UnsupportedError where it cannot be recorded.
RayNode recordGpuRayTree(VulkanContext& context, const Scene& scene, const ExplainOptions& options);

// Returns the exit status.
int runExplain(const ExplainOptions& options);

}  // namespace eclair
