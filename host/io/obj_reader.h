// obj_reader.h — Wavefront OBJ + MTL meshes (through tinyobjloader) into a Scene's triangles and
// materials. Polygons are ear-clipped; faces whose vertices all carry normals are smooth, others
// faceted; zero-area faces are dropped (and counted in Scene::notes). MTL mapping (illum table in
// docs/scene-format.md): Kd -> Sd with kd 1, Ks -> Ss with ks 1, Ns -> n, Ka's largest component
// -> ka, Ni -> ior; transparency d/Tr -> kt and Ks -> kr only where illum asks for ray tracing.
#pragma once

#include <string>

#include "scene/scene.h"

namespace eclair {

// Geometry and materials only (no camera or lights). Throws SceneError naming the file and line
// for malformed input (bad numbers, NaN, face indices out of range, short faces, missing .mtl).
Scene readObj(const std::string& path);

// Gives a bare mesh scene a camera that frames its bounds, a light near the camera and a little
// ambient light, so `eclair render mesh.obj` shows something sensible.
void frameMeshScene(Scene& scene);

}  // namespace eclair
