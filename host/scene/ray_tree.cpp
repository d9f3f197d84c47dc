#include "scene/ray_tree.h"

namespace eclair {

const char* rayNodeKindName(RayNodeKind kind) {
    switch (kind) {
    case RayNodeKind::Camera: return "camera";
    case RayNodeKind::Reflected: return "reflected";
    case RayNodeKind::Refracted: return "refracted";
    case RayNodeKind::TirMirror: return "TIR mirror";
    }
    return "?";
}

const char* rayCutName(RayCut cut) {
    switch (cut) {
    case RayCut::None: return "";
    case RayCut::MaxDepth: return "max_depth";
    case RayCut::MinWeight: return "min_weight";
    }
    return "?";
}

}  // namespace eclair
