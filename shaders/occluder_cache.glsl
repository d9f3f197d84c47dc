// occluder_cache.glsl — per workgroup (a tile's neighbouring pixels), the primitive that last
// blocked each light's shadow rays completely; shadowTransmittance tests it before any traversal
// (POV-Ray's shadow cache, shared by a tile as POV-Ray's is by a thread's consecutive pixels).
// A cached primitive only answers when the ray really crosses it in (0, tMax) with a filter of
// zero, which makes the whole product zero: whichever invocation wrote the slot last, the cache
// can save work, never change a shadow (OccluderCache.ChangesNoPixelAndNoRayCount compares a
// render with it to one without, bit for bit). Compiled out with shadows off or
// kSpecOccluderCache false (GpuRenderOptions::occluderCache).
#ifndef ECLAIR_OCCLUDER_CACHE_GLSL
#define ECLAIR_OCCLUDER_CACHE_GLSL

#include "scene_buffers.glsl"

const uint kOccluderCacheSlots = 8u;  // point lights first, then area lights; later lights go uncached
const uint kNoOccluder = 0xFFFFFFFFu;
const bool kOccluderCache = kShadows && kOccluderCacheOn;

shared uint sOccluders[kOccluderCacheSlots];
uint gOccluderSlot = kNoOccluder;  // the slot of the light whose shadow rays are traced next

// Empties the workgroup's slots; called by every invocation at the top of main. No barrier: a
// slot read before it is cleared, or while another invocation writes it, holds some uint, which
// is at worst a primitive tested in vain (cachedOccluder checks the index, the caller the
// crossing), and lavapipe runs a workgroup with a barrier as coroutines switched at each one,
// which cost the bunny's shadow rays a third of their speed.
void clearOccluderCache() {
    if (kOccluderCache && gl_LocalInvocationIndex < kOccluderCacheSlots) sOccluders[gl_LocalInvocationIndex] = kNoOccluder;
}

// Called before the shadow rays of one light: point light i is slot i, area light i slot
// pointLightCount + i.
void selectOccluderSlot(uint slot) {
    if (kOccluderCache) gOccluderSlot = slot < kOccluderCacheSlots ? slot : kNoOccluder;
}

// The primitive (index into primitives[]) to test first, or kNoOccluder.
uint cachedOccluder() {
    if (!kOccluderCache || gOccluderSlot == kNoOccluder) return kNoOccluder;
    uint i = sOccluders[gOccluderSlot];
    return i < frame.primitiveCount ? i : kNoOccluder;
}

// Called with the primitive that made a shadow ray's transmittance zero.
void rememberOccluder(uint primitive) {
    if (kOccluderCache && gOccluderSlot != kNoOccluder) sOccluders[gOccluderSlot] = primitive;
}

#endif
