// obj_reader.h — Wavefront OBJ meshes (with MTL materials, io/mtl_reader.h) into a Scene's
// triangles and materials. One pass over the lines both checks and reads them, so errors name the
// line the data came from. Polygons of any size are ear-clipped; faces whose vertices all carry
// normals are smooth, others faceted; zero-area faces are dropped (and counted in Scene::notes).
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "io/text_file.h"
#include "scene/polygon_triangulation.h"
#include "scene/scene.h"

namespace eclair {

// The most vertices one face may have (docs/scene-format.md, "Limits"): any polygon's limit.
inline constexpr std::size_t kMaxFaceVertices = kMaxPolygonVertices;

// Geometry and materials only (no camera or lights). Throws SceneError naming the file and line
// for malformed input (bad numbers, NaN, face indices out of range, short or oversized faces,
// missing .mtl).
Scene readObj(const std::string& path);
// The same, counting the OBJ and its material files in one load's `budget` (io/text_file.h).
Scene readObj(const std::string& path, ReadBudget& budget);

// A material library an OBJ names: where it was found (for messages) and its text.
struct MtlLibrary {
    std::string source;
    std::string text;
};
// Finds and reads the library an OBJ names with "mtllib name"; throws SceneError when it cannot.
using MtlLibraryReader = std::function<MtlLibrary(const std::string& name)>;

// readObj on text already in memory; `sourceName` is used in messages and as Scene::sourcePath,
// `readMtl` supplies each mtllib (readObj reads them next to the OBJ file).
Scene parseObj(std::string_view text, const std::string& sourceName, const MtlLibraryReader& readMtl);

// Gives a bare mesh scene a camera that frames its bounds, a light near the camera and a little
// ambient light, so `eclair render mesh.obj` shows something sensible.
void frameMeshScene(Scene& scene);

}  // namespace eclair
