// path_signature.h — the ray tree's path signature, computed the same way by the shader (with
// kSpecProbe) and by the CPU reference, so that the two backends' ray trees can be compared
// pixel by pixel (stability cases S13 and S15, docs/stability.md).
//
// Every node of the tree contributes signatureNode(path, surface, shadowBits):
//   path        the node's place in the tree: 1 for the camera ray, 2p for the mirror child of
//               node p (also when it replaces a totally reflected refraction), 2p + 1 for the
//               refracted child (kept modulo 2^30: paths beyond depth 29 wrap);
//   surface     what the ray hit: surfaceId(kind, index into the scene's list of that kind), the
//               kind a primitive kind (sphere 0, triangle 1, cone 2) or kSurfacePlane;
//               kSignatureMiss when nothing;
//   shadowBits  bit i set when the shadow ray to point light i was blocked (0 for a miss).
// The signature is the sum of the contributions modulo 2^32, so it does not depend on the order
// in which a backend walks the tree. Read by g++ and glslangValidator alike, like gpu_types.h.
#ifndef ECLAIR_PATH_SIGNATURE_H
#define ECLAIR_PATH_SIGNATURE_H

#include "shared_format.h"

ECLAIR_FORMAT_BEGIN

// A surface of the scene as one word: its kind in bits 28-31, its index among the scene's surfaces
// of that kind in bits 0-27. Primitive kinds are those of Primitive::tag (gpu_types.h).
ECLAIR_CONST uint kSurfaceKindShift = 28u;
ECLAIR_CONST uint kSurfaceIndexMask = 0x0FFFFFFFu;
ECLAIR_CONST uint kSurfacePlane = 3u;
ECLAIR_FUNCTION uint surfaceId(uint kind, uint index) { return kind << kSurfaceKindShift | index; }

ECLAIR_CONST uint kSignatureMiss = 0xFFFFFFFFu;
ECLAIR_CONST uint kSignatureRoot = 1u;

// A 32-bit integer finaliser (xor-shift-multiply, the constants of Wellons' "lowbias32"), so
// that nearby paths and indices give unrelated contributions.
ECLAIR_FUNCTION uint signatureScramble(uint h) {
    h ^= h >> 16u;
    h *= 0x7feb352du;
    h ^= h >> 15u;
    h *= 0x846ca68bu;
    h ^= h >> 16u;
    return h;
}

ECLAIR_FUNCTION uint signatureNode(uint path, uint surface, uint shadowBits) {
    return signatureScramble(signatureScramble(signatureScramble(path) ^ surface) + shadowBits);
}

ECLAIR_CONST uint kSignaturePathMask = 0x3FFFFFFFu;  // the shader keeps a path in 30 bits
ECLAIR_FUNCTION uint signatureMirrorChild(uint path) { return (path * 2u) & kSignaturePathMask; }
ECLAIR_FUNCTION uint signatureRefractedChild(uint path) { return (path * 2u + 1u) & kSignaturePathMask; }

#ifdef __cplusplus
static_assert(kSurfaceIndexMask == (1u << kSurfaceKindShift) - 1u);
static_assert(surfaceId(kSurfacePlane, kSurfaceIndexMask) != kSignatureMiss, "a miss is no surface");
#endif
ECLAIR_FORMAT_END

#endif
