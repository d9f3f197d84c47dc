#version 450
// whitted.comp — one invocation per pixel traces the whole Whitted ray tree of its camera ray.
//
// GLSL has no recursion, so the tree is walked depth first from an explicit stack of pending rays.
// Each pending ray carries the factor `coefficient` by which its intensity enters the pixel (the
// product of the (1 - kt) kr and kt factors and of the child-ray attenuations above it) and the
// `weight` used for the min_weight cut-off (the same product without the attenuations). A node adds
// coefficient * (1 - kt) * local and pushes its mirror and refracted children. What the lab
// measures beside the image goes through the hooks of instruments.glsl, which compile to nothing
// unless their specialization constants are on.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require    // packet_traversal.glsl
#extension GL_KHR_shader_subgroup_ballot : require  // packet_traversal.glsl
#extension GL_KHR_shader_subgroup_shuffle : require  // refinement's sample lanes (kSampleLanes)

#include "instruments.glsl"
#include "path_signature.h"
#include "phong_shading.glsl"
#include "pixel_sampler.glsl"
#include "srgb.glsl"

layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize, local_size_z = 1) in;

const uint kKindCamera = 0u;
const uint kKindReflected = 1u;
const uint kKindRefracted = 2u;

struct PendingRay {
    vec3 origin;
    float coefficient;
    vec3 direction;
    float weight;
    uint depth;
    uint kind;  // kKind*; in layer passes, bits 8 and up: the kLayer* the ray's light feeds
    uint path;  // the node's place in the tree (path_signature.h), for the probe
};

// Rays one sample traced: camera, reflected and refracted rays by kind, and shadow rays.
struct RayCounts {
    uvec3 byKind;
    uint shadow;
};

// Snell's law for a unit direction d and a unit normal N facing d's origin side (dot(N, d) < 0),
// eta = n_from / n_to. Returns false on total internal reflection.
bool refractDirection(vec3 d, vec3 N, float eta, out vec3 refracted) {
    float cosIncident = -dot(N, d);
    float sin2Transmitted = eta * eta * max(0.0f, 1.0f - cosIncident * cosIncident);
    if (sin2Transmitted >= 1.0f) return false;
    float cosTransmitted = sqrt(1.0f - sin2Transmitted);
    refracted = normalize(eta * d + (eta * cosIncident - cosTransmitted) * N);
    return true;
}

// The ray-tree hash of a sample (adaptive antialiasing): what it hit at every node, the branch
// taken and the shadow-ray outcomes, so samples that see different things are told apart even
// when their colours are close. Compiled out unless this is an adaptive pass.
const bool kAdaptivePass = kPass == kPassAdaptiveBase || kPass == kPassAdaptiveRefine;

// kPassShadeHits: the camera ray's hit that kPassCameraHits listed for this invocation's pixel.
CameraHit gCameraHit;
// kPassAdaptiveRefine traces a pixel's samples gSampleLanes at a time (the dispatch's, a power of
// 2 up to kSampleLanes), a lane each; gSampleLane: which of them this invocation traces.
const bool kLaneSamples = kPass == kPassAdaptiveRefine;
uint gSampleLanes = 1u;
uint gSampleLane = 0u;

// This invocation's place in its subgroup's run of invocations (kSampleLanes > 1: numbered by
// subgroup, so that a pixel's lanes lie in one; the host keeps kSampleLanes a divisor of the
// fewest lanes a subgroup may have).
uint laneIndex() {
    return kSampleLanes > 1u ? gl_SubgroupID * gl_SubgroupSize + gl_SubgroupInvocationID : gl_LocalInvocationIndex;
}
void mixHash(inout uint h, uint value) {
    h ^= value + 0x9e3779b9u + (h << 6u) + (h >> 2u);
}

// Layer passes (kLayer != kLayerImage, `render --aov`): a ray's kind without its layer bits, and
// the layer its light feeds. The camera ray feeds the ambient, diffuse, specular and background
// layers itself; its children feed reflection or refraction, and their children what they feed.
const bool kLayerPass = kLayer != kLayerImage;
uint kindOf(PendingRay ray) { return kLayerPass ? ray.kind & 0xFFu : ray.kind; }
uint childKind(PendingRay parent, uint kind, uint layer) {
    if (!kLayerPass) return kind;
    return kind | (parent.depth == 0u ? layer : parent.kind >> 8u) << 8u;
}

// The camera node's share of a local term layer: its local colour with only that term's
// coefficients, shadowed alike (the shadow rays traced again are not counted).
vec3 cameraTerm(vec3 P, vec3 shadowOrigin, vec3 N, vec3 V, Material m, ShadowRays shadows) {
    if (kLayer == kLayerAmbient) return m.ka * m.diffuse * frame.ambient.rgb;
    m.ka = 0.0f;
    if (kLayer == kLayerDiffuse) {
        m.ks = 0.0f;
        m.fresnel = 0u;
    } else {
        m.kd = 0.0f;
    }
    uint unused;
    return localColour(P, shadowOrigin, N, V, m, shadows, unused);
}

// The unit direction of the camera ray through film position `film` (pixels, from the top-left
// corner; row 0 is the top of the image).
vec3 cameraDirection(vec2 film) {
    float sx = 2.0f * film.x / float(frame.width) - 1.0f;
    float sy = 1.0f - 2.0f * film.y / float(frame.height);
    return normalize(frame.axisW.xyz + sx * frame.axisU.xyz + sy * frame.axisV.xyz);
}

// The rays of a sample's tree still to trace (traceCameraRay): a node's refracted child waits
// here while its mirror child's subtree is traced.
PendingRay gRayStack[kStackSize];
uint gRayStackSize = 0u;

// What a sample's tree has gathered so far: its radiance, in layer passes its kLayer value, and
// its shadow rays.
struct TreeSums {
    vec3 colour;
    vec3 layer;
    ShadowRays shadows;
};

// One node of a sample's ray tree: traces `ray` and adds what it contributes to `sums`, the
// children it spawns to `counts` and what it saw to `hash`. True where the node spawns a ray,
// `ray` then the one to trace next: its mirror child (its refracted child, where it has both,
// pushed on gRayStack and traced after the mirror child's subtree), or its only child. That is
// the order of pushing both children and popping the mirror child first, without the store and
// load of a private array (lavapipe makes each lane by lane) for the rays that go next. Kernel
// instructions at 128² against the loop over a private stack: the thin poles at 16 spp 1,577.5 →
// 1,344.6 M, balls-sf2 125.1 → 113.6 M, the showcase at 2 spp 1,089.2 → 1,047.6 M,
// features/diffuse 21.65 → 21.26 M; the bunny at 160×120 30.51 → 30.64 M.
bool traceNode(inout PendingRay ray, inout TreeSums sums, inout RayCounts counts, inout uint hash) {
    // (Without reflection or refraction the camera ray is the only one: no search is compiled in.)
    bool listedHit = kPass == kPassShadeHits && (ray.kind == kKindCamera || (!kReflection && !kRefraction));

    HitRecord hit;
    // Only rays that weigh at least the threshold enter the hash: what a lighter ray sees
    // cannot move the pixel by the threshold, so its edges need no refinement.
    bool hashed = kAdaptivePass && ray.weight >= frame.aaThreshold;
    if (!listedHit) countRayClass(ray.kind == kKindCamera ? kTraversalClassCamera : kTraversalClassSecondary);
    if (listedHit) {
        hit = HitRecord(gCameraHit.t, gCameraHit.kind, gCameraHit.index, gCameraHit.weights);
    } else if (!closestHit(ray.origin, ray.direction, kindOf(ray) == kKindCamera, hit)) {
        if (hashed) mixHash(hash, 0xFFFFFFFFu);
        probeMiss(ray.path);
        recordTreeNode(ray.origin, ray.direction, ray.weight, ray.coefficient, kindOf(ray), ray.depth, ray.path,
                       -1.0f, kSignatureMiss, 0u, vec3(0.0f), vec3(0.0f), 0.0f, 0.0f, 0.0f);
        sums.colour += ray.coefficient * frame.background.rgb;
        bool feeds = ray.depth == 0u ? kLayer == kLayerBackground : kLayer == ray.kind >> 8u;
        if (kLayerPass && feeds) sums.layer += ray.coefficient * frame.background.rgb;
        return false;
    }
    if (hashed) mixHash(hash, surfaceId(hit.kind, hit.index) ^ (kindOf(ray) << 26u));
    float coefficient = ray.coefficient;
    if (kRayAttenuation && ray.depth > 0u) {
        coefficient *= distanceAttenuation(frame.rayAttenuation, hit.t);
    }

    // Orient the normals towards the incoming ray (both sides are surfaces). The geometric
    // normal decides inside/outside and the side spawned rays start on; the shading normal
    // (interpolated on smooth triangles) lights the point and bends the child rays, unless it
    // faces away from the viewer, where the geometric normal stands in.
    SurfaceHit surface = surfaceAt(hit, ray.origin, ray.direction);
    Material m = materialAt(surface.material);
    vec3 P = surface.point;
    bool entering = dot(ray.direction, surface.normal) < 0.0f;
    vec3 Ng = entering ? surface.normal : -surface.normal;
    vec3 N = entering ? surface.shadingNormal : -surface.shadingNormal;
    vec3 V = -ray.direction;
    if (kSmoothNormals && dot(N, V) <= 0.0f) N = Ng;
    vec3 above = spawnPoint(P, surface.error, Ng, 1.0f);  // shadow and mirror rays start here

    float kt = m.kt;  // (1 - kt) weighs the local colour even where no ray is refracted
    uint blockedLights;
    uint shadowRaysBefore = sums.shadows.traced;
    if (kLayerPass && ray.depth == 0u) {
        if (kLayer == kLayerDepth) sums.layer = vec3(hit.t);
        if (kLayer == kLayerNormal) sums.layer = N;
        if (kLayer == kLayerAlbedo) sums.layer = m.diffuse;
        if (kLayer <= kLayerSpecular) {
            sums.layer += coefficient * (1.0f - kt) * cameraTerm(P, above, N, V, m, sums.shadows);
        }
    }
    vec3 local = localColour(P, above, N, V, m, sums.shadows, blockedLights);
    sums.colour += coefficient * (1.0f - kt) * local;
    if (kLayerPass && ray.depth > 0u && kLayer == ray.kind >> 8u) sums.layer += coefficient * (1.0f - kt) * local;
    probeSpawn(P, above, sums.shadows.traced - shadowRaysBefore);
    if (hashed) mixHash(hash, blockedLights);
    if (kindOf(ray) == kKindCamera) probeCameraHit(hit.t, P);
    probeHit(ray.path, hit.kind, hit.index, blockedLights);
    if (ray.depth >= frame.maxDepth) {
        recordTreeNode(ray.origin, ray.direction, ray.weight, coefficient, kindOf(ray), ray.depth, ray.path,
                       hit.t, recordedSurface(hit.kind, hit.index), blockedLights, local,
                       m.ka * m.diffuse * frame.ambient.rgb, kt, -1.0f, -1.0f);
        return false;
    }

    // Children: the mirror ray weighs (1 - kt) kr, the refracted ray kt; on total internal
    // reflection the refracted ray is replaced by the mirror ray, which then carries both.
    float mirrorFactor = kReflection ? (1.0f - kt) * m.kr : 0.0f;
    float refractFactor = 0.0f;
    vec3 refracted = vec3(0.0f);
    if (kRefraction && kt > 0.0f) {
        float eta = entering ? 1.0f / m.ior : m.ior;
        if (refractDirection(ray.direction, N, eta, refracted)) {
            refractFactor = kt;
        } else {
            mirrorFactor += kt;
        }
    }
    recordTreeNode(ray.origin, ray.direction, ray.weight, coefficient, kindOf(ray), ray.depth, ray.path, hit.t,
                   recordedSurface(hit.kind, hit.index), blockedLights, local,
                   m.ka * m.diffuse * frame.ambient.rgb, kt, mirrorFactor, refractFactor);
    float refractWeight = ray.weight * refractFactor;
    const bool refracts = refractFactor > 0.0f && refractWeight >= frame.minWeight;
    PendingRay refractedRay;
    if (refracts) {
        vec3 below = spawnPoint(P, surface.error, Ng, -1.0f);
        probeSpawn(P, below, 1u);
        ++counts.byKind[kKindRefracted];
        refractedRay = PendingRay(below, coefficient * refractFactor, refracted, refractWeight, ray.depth + 1u,
                                  childKind(ray, kKindRefracted, kLayerRefraction), signatureRefractedChild(ray.path));
    }
    float mirrorWeight = ray.weight * mirrorFactor;
    if (mirrorFactor > 0.0f && mirrorWeight >= frame.minWeight) {
        vec3 mirror = normalize(ray.direction + 2.0f * dot(V, N) * N);
        probeSpawn(P, above, 1u);
        ++counts.byKind[kKindReflected];
        if (refracts) gRayStack[gRayStackSize++] = refractedRay;
        ray = PendingRay(above, coefficient * mirrorFactor, mirror, mirrorWeight, ray.depth + 1u,
                         childKind(ray, kKindReflected, kLayerReflection), signatureMirrorChild(ray.path));
        return true;
    }
    if (refracts) ray = refractedRay;
    return refracts;
}

// Radiance along the camera ray through film position `film`. Adds the rays it traces to
// `counts` and what they saw to `hash`; in layer passes, `layer` gets the sample's kLayer value.
// kPassShadeHits: the camera ray and its hit are gCameraHit's (counted by kPassCameraHits).
// Without reflection or refraction the camera ray is the whole tree: one node and no loop.
vec3 traceCameraRay(vec2 film, inout RayCounts counts, inout uint hash, out vec3 layer) {
    vec3 direction = kPass == kPassShadeHits ? gCameraHit.direction : cameraDirection(film);
    PendingRay ray = PendingRay(frame.eye.xyz, 1.0f, direction, 1.0f, 0u, kKindCamera, kSignatureRoot);
    probeCameraRay(direction);
    if (kPass != kPassShadeHits) ++counts.byKind[kKindCamera];  // (kPassCameraHits counted it)
    TreeSums sums = TreeSums(vec3(0.0f), vec3(0.0f), ShadowRays(0u, false));
    if (!kReflection && !kRefraction) {
        countLoopIteration();
        traceNode(ray, sums, counts, hash);
    } else {
        gRayStackSize = 0u;
        // Rays are counted where they are made (the camera ray above, children in traceNode),
        // not at the top of this loop's body: there lavapipe (Mesa 22.3.6) added one more to
        // about a tenth of the invocations (the last ray of a tree counted twice, images
        // unchanged; RayCountsOfKnownTrees fails). A `while (more)` flag instead of the break
        // counted right but costs 13 % more instructions on the thin poles.
        while (true) {
            countLoopIteration();
            if (!traceNode(ray, sums, counts, hash)) {
                if (gRayStackSize == 0u) break;
                ray = gRayStack[--gRayStackSize];
            }
        }
    }
    counts.shadow += sums.shadows.traced;
    layer = sums.layer;
    return sums.colour;
}

// Adds one sample's ray counts to RayCounters. Atomics are costly (on lavapipe they were half the
// time of a miss-only frame), so where the device can, a subgroup sums first and one lane adds;
// zero counts add nothing. Only the kinds this pipeline can trace are summed: lavapipe sums lane
// by lane (the camera-hit pass: 2 % of the bunny's camera-ray kernel instructions for three sums of zeros).
void reportRayCounts(RayCounts rays) {
    uvec4 counts = uvec4(rays.byKind[kKindCamera], rays.shadow, rays.byKind[kKindReflected],
                         rays.byKind[kKindRefracted]);
    if (kSubgroupCounters) {
        // kPassShadeHits counts no camera ray (kPassCameraHits did), kPassCameraHits nothing else.
        if (kPass != kPassShadeHits) counts.x = subgroupAdd(counts.x);
        if (kShadows && kPass != kPassCameraHits) counts.y = subgroupAdd(counts.y);
        if (kReflection && kPass != kPassCameraHits) counts.z = subgroupAdd(counts.z);
        if (kRefraction && kPass != kPassCameraHits) counts.w = subgroupAdd(counts.w);
        if (!subgroupElect()) return;
    }
    if (counts.x != 0u) atomicAdd(counters.camera, counts.x);
    if (counts.y != 0u) atomicAdd(counters.shadow, counts.y);
    if (counts.z != 0u) atomicAdd(counters.reflected, counts.z);
    if (counts.w != 0u) atomicAdd(counters.refracted, counts.w);
}

// Which pixel this invocation serves: a pixel of the tile, or an item of the work list.
bool assignment(out uvec2 pixel, out uvec2 local) {
    if (kPass == kPassShadeHits) {
        uint item = listGroup() * kListGroupSize + gl_LocalInvocationIndex;
        if (item >= hitHead.listed) return false;
        gCameraHit = cameraHits[item];
        local = uvec2(gCameraHit.slot % tile.extent.x, gCameraHit.slot / tile.extent.x);
        pixel = tile.origin + local;
        return true;
    }
    if (kPass == kPassAdaptiveRefine) {
        // gSampleLanes consecutive lanes of one subgroup serve one listed pixel, a sample each, so
        // that a dispatch covers gSampleLanes sample indices (a level to 32 is 5 dispatches, not 30;
        // on lavapipe each costs ~0.2 ms) and a pixel's rays go down the BVH side by side.
        uint slot = listGroup() * kListGroupSize + laneIndex();
        uint item = slot / gSampleLanes;
        gSampleLane = slot % gSampleLanes;
        if (item >= adaptive.listCount[tile.listIn]) return false;
        uint packed = workLists[workListSlot(tile.listIn, item)];
        pixel = uvec2(packed & 0xFFFFu, packed >> 16u);
        local = uvec2(0u);
        return true;
    }
    // Rows of workgroups spread over the tile where the host asks (a CPU device's threads each
    // take a contiguous run of workgroups: in order, one would get the sky and one the scene).
    uvec2 group = gl_WorkGroupID.xy;
    if (tile.groupRowStride > 1u) group.y = group.y * tile.groupRowStride % gl_NumWorkGroups.y;
    // Morton order: invocation bits 0, 2, 4 give x and bits 1, 3, 5 give y within the group.
    uint i = gl_LocalInvocationIndex;
    local = group * kWorkgroupSize +
            (kMortonPixels ? uvec2((i & 1u) | (i >> 1u & 2u) | (i >> 2u & 4u), (i >> 1u & 1u) | (i >> 2u & 2u) | (i >> 3u & 4u))
                           : gl_LocalInvocationID.xy);
    if (local.x >= tile.extent.x || local.y >= tile.extent.y) return false;
    pixel = tile.origin + local;
    return true;
}

// Tile-local sum of the samples so far (kPassImage; the host divides by their number).
void addToTile(uvec2 local, vec3 stored) {
    uint slot = local.y * tile.extent.x + local.x;
    // A branch, not a select: a select loads the sum (lane by lane on lavapipe) for the first
    // sample too (0.8 % of the bunny's camera-ray kernel instructions).
    if (tile.sampleIndex == 0u) {
        radiance[slot] = vec4(stored, 1.0f);
    } else {
        radiance[slot] += vec4(stored, 1.0f);
    }
}

// The next free items of the camera hit list for the lanes where `listed`: one atomic add per
// subgroup where the device sums over subgroups (the lanes of one add are the subgroup's).
uint appendCameraHit(bool listed) {
    if (!kSubgroupCounters) return listed ? atomicAdd(hitHead.count, 1u) : 0u;
    uint mine = listed ? 1u : 0u;
    uint before = subgroupExclusiveAdd(mine), total = subgroupAdd(mine);
    uint first = 0u;
    if (subgroupElect() && total != 0u) first = atomicAdd(hitHead.count, total);
    return subgroupMax(first) + before;
}

// kPassCameraHits: the camera ray of this sample; a miss is stored as kPassImage stores it (the
// background, clamped alike), a hit listed for kPassShadeHits.
void traceCameraHit(vec2 film, uvec2 local) {
    vec3 direction = cameraDirection(film);
    countRayClass(kTraversalClassCamera);
    HitRecord hit;
    bool found = closestHit(frame.eye.xyz, direction, true, hit);
    uint item = appendCameraHit(found);
    if (found) {
        cameraHits[item] = CameraHit(direction, hit.t, hit.weights, local.y * tile.extent.x + local.x,
                                     hit.kind, hit.index, 0u, 0u);
    } else {
        vec3 c = 1.0f * frame.background.rgb;  // the camera ray's coefficient, as traceCameraRay adds it
        addToTile(local, kSampling ? clamp(c, 0.0f, 1.0f) : c);
    }
    reportInstruments();
    reportRayCounts(RayCounts(uvec3(1u, 0u, 0u), 0u));
}

// kLaneSamples with kSampleLanes > 1: the samples of a pixel's gSampleLanes lanes added to it in
// ascending sample order, as one dispatch per sample index adds them (the same sums, bit for
// bit), and stored by its first lane. Every lane of the pixel runs the loop (the shuffles read
// its lanes); `traced` is false where a lane had no sample to trace (the pixel had it, or the
// level wants no more).
void addLaneSamples(PixelSamples p, uint index, bool traced, vec3 stored, vec3 c, uint hash) {
    const uint first = gl_SubgroupInvocationID - gSampleLane;
    const vec3 e = srgbEncode(c);
    for (uint k = 0u; k < kSampleLanes; ++k) {
        if (k == gSampleLanes) break;
        uint from = first + k;
        if (!subgroupShuffle(traced, from)) continue;  // the same for every lane of the pixel
        p.sum += subgroupShuffle(stored, from);
        p.count = tile.sampleIndex + k + 1u;
        vec3 laneSrgb = subgroupShuffle(e, from);
        uint laneHash = subgroupShuffle(hash, from);
        p.srgbSum += laneSrgb;
        p.srgbSquares += laneSrgb * laneSrgb;
        if (laneHash != p.hash) p.flags |= kPixelHashMismatch;
    }
    if (gSampleLane == 0u) pixelSamples[index] = p;
}

// Each invocation traces one sample, tile.sampleIndex, of its pixel (the refinement: sample
// tile.sampleIndex + gSampleLane) and adds it to what the earlier dispatches gathered: one sample
// per invocation keeps every invocation's ray tree small (see kLoopGuard), one dispatch per sample
// index (per gSampleLanes of them) the sums in ascending sample order, whatever the lists' order.
void main() {
    loadFrame();
    clearOccluderCache();
    if (kLaneSamples) gSampleLanes = clamp(tile.sampleLanes, 1u, kSampleLanes);
    uvec2 pixel, local;
    if (!assignment(pixel, local)) return;
    const uint s = tile.sampleIndex + gSampleLane;
    const uint index = pixel.y * frame.width + pixel.x;
    PixelSamples p = PixelSamples(vec3(0.0f), 0u, vec3(0.0f), 0u, vec3(0.0f), 0u);
    if (kPass == kPassAdaptiveRefine || (kAdaptivePass && s > 0u)) {  // (lane 0 of a refined pixel may be at 0)
        p = pixelSamples[index];
    }
    // Not at these lanes' samples yet, or past them (every lane of a pixel decides alike).
    if (kLaneSamples && (p.count < tile.sampleIndex || p.count >= tile.sampleIndex + gSampleLanes)) return;
    // The level's target; a pixel of a dense block's: tile.denseSpp at most; a stepped pixel's:
    // the cap detection left in its flags (render_limits.h).
    const uint cap = p.flags >> kPixelStepShift;
    uint target = (p.flags & kPixelDense) != 0u ? min(tile.levelTarget, tile.denseSpp) : tile.levelTarget;
    if (cap != 0u) target = min(target, cap);
    if (kLaneSamples && p.count >= target) return;
    // A lane traces its sample where the pixel has those before it and the pass wants it.
    const bool traces = !kLaneSamples || (s >= p.count && s < target);

    RayCounts rays = RayCounts(uvec3(0u), 0u);
    uint hash = 0u;
    vec3 c = vec3(0.0f), layer = vec3(0.0f);
    if (traces) {
        vec2 offset = kSampling ? sampleOffset(pixel, s, frame.sampleSeed) : vec2(0.5f);
        if (kPass == kPassCameraHits) {
            traceCameraHit(vec2(pixel) + offset, local);
            return;
        }
        recordTreeFor(pixel, s);
        c = traceCameraRay(vec2(pixel) + offset, rays, hash, layer);
        storeRecordedTree();
        if (kSampling) {
            vec3 clamped = clamp(c, 0.0f, 1.0f);  // the display-referred box-filter average
            // A clamped sample's terms are scaled as the clamp scaled it, so the layers still sum to it.
            if (kLayer <= kLayerBackground) layer *= mix(vec3(1.0f), clamped / c, greaterThan(c, clamped));
            c = clamped;
        }
    }
    const vec3 stored = kLayerPass ? layer : c;  // what the image accumulates

    if (kProbe) {
        storeProbe(local.y * tile.extent.x + local.x);
    } else if (kLaneSamples && kSampleLanes > 1u) {
        addLaneSamples(p, index, traces, stored, c, hash);
    } else if (kPass == kPassImage || kPass == kPassShadeHits) {
        addToTile(local, stored);
    } else {
        vec3 e = srgbEncode(c);  // refinement follows the image in layer passes too
        p.sum += stored;
        p.count = s + 1u;
        p.srgbSum += e;
        p.srgbSquares += e * e;
        if (s == 0u) p.hash = hash;
        else if (hash != p.hash) p.flags |= kPixelHashMismatch;
        pixelSamples[index] = p;
    }

    reportInstruments();
    reportRayCounts(rays);
}
