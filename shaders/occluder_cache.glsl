// occluder_cache.glsl — per invocation (one sample's ray tree), the primitive that last blocked
// each light's shadow rays completely; shadowTransmittance tests it before any traversal
// (POV-Ray's shadow cache). A cached primitive only answers when the ray really crosses it in
// (0, tMax) with a filter of zero, which makes the whole product zero: the cache can save work,
// never change a shadow. Compiled out with shadows off.
#ifndef ECLAIR_OCCLUDER_CACHE_GLSL
#define ECLAIR_OCCLUDER_CACHE_GLSL

#include "scene_buffers.glsl"

const uint kOccluderCacheSlots = 8u;  // point lights first, then area lights; later lights go uncached
const uint kNoOccluder = 0xFFFFFFFFu;
const bool kOccluderCache = kShadows;

uint gOccluders[kOccluderCacheSlots] = uint[](kNoOccluder, kNoOccluder, kNoOccluder, kNoOccluder,
                                             kNoOccluder, kNoOccluder, kNoOccluder, kNoOccluder);
uint gOccluderSlot = kNoOccluder;  // the slot of the light whose shadow rays are traced next

// Called before the shadow rays of one light: point light i is slot i, area light i slot
// pointLightCount + i.
void selectOccluderSlot(uint slot) {
    if (kOccluderCache) gOccluderSlot = slot < kOccluderCacheSlots ? slot : kNoOccluder;
}

// The primitive (index into primitives[]) to test first, or kNoOccluder.
uint cachedOccluder() {
    return kOccluderCache && gOccluderSlot != kNoOccluder ? gOccluders[gOccluderSlot] : kNoOccluder;
}

// Called with the primitive that made a shadow ray's transmittance zero.
void rememberOccluder(uint primitive) {
    if (kOccluderCache && gOccluderSlot != kNoOccluder) gOccluders[gOccluderSlot] = primitive;
}

#endif
