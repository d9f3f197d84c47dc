// nff_reader.h — Eric Haines' Neutral File Format (NFF.TXT v3.9, as the SPD generators write it)
// into a Scene. The mapping to Eclair's model is documented in docs/scene-format.md:
//   * lights: N `l` lights of intensity 1/sqrt(N) each (SPD's own POV-Ray export), times their
//     optional colour; no distance attenuation; no ambient light (NFF has none);
//   * `f r g b Kd Ks Shine T ior`: Sd = (r, g, b), kd = Kd, ks = kr = Ks (NFF's one specular
//     weight drives both the highlight and the mirror ray), Ss = white, n = Shine, kt = T;
//   * polygons (`p`, concave too) are ear-clipped into triangles, `pp` patches are smooth
//     triangles; everything is two-sided;
//   * max depth 4 (SPD: five levels including the eye ray), min weight 0.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace eclair {

// Parses NFF text; `sourceName` is used in messages ("file:line: problem") and as sourcePath.
Scene parseNff(std::string_view text, const std::string& sourceName);

}  // namespace eclair
