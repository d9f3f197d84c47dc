// instruments.glsl — what the kernel records beside the image, behind hooks that compile to
// nothing unless their specialization constant is on. Their state lives here and is touched only
// by these hooks; the renderer calls them and reads nothing back.
//   kLoopGuard   loop iterations, against lavapipe's per-invocation limit (RayCounters::loopLimit)
//   kCountNodes  BVH nodes visited (RayCounters::nodes), and per ray class the nodes and the
//                primitive tests by kind (RayCounters::tests, `eclair-lab bench-counts`), and the
//                shadow rays the occluder cache answered (RayCounters::occluderCacheHits)
//   kRecordTree  every node of one pixel sample's ray tree (RayTreeLog, `eclair explain`)
//   kProbe       the pixel's PixelProbe, written instead of its colour (`eclair-lab stability`),
//                and how far spawned rays start from their hit points (RayCounters::spawnsWithin*)
// The includer enables GL_KHR_shader_subgroup_arithmetic (reportInstruments).
#ifndef ECLAIR_INSTRUMENTS_GLSL
#define ECLAIR_INSTRUMENTS_GLSL

#include "path_signature.h"
#include "scene_buffers.glsl"

// lavapipe (llvmpipe) ends every loop of an invocation once all its loops together have run
// 65,535 iterations (LP_MAX_TGSI_LOOP_ITERATIONS, one counter per invocation), which would
// silently cut ray trees short. On such devices every loop counts its iterations, and the kernel
// reports invocations that come near the limit; the host refuses the image. Each invocation
// traces one camera sample, which keeps heavy scenes far below it.
uint gLoopIterations = 0u;
uvec2 gSpawnsWithin = uvec2(0u);  // spawned rays within 8 and 64 ulps of max|P_i| (probes)
uint gTraversalClass = kTraversalClassCamera;  // of the ray closestHit traces next
uint gTraversalTests[kTraversalClassCount * kTraversalTestCount] =
    uint[](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
uint gOccluderCacheHits = 0u;
PixelProbe gProbe = PixelProbe(vec3(0.0f), -1.0f, vec3(0.0f), 0u);

// Called at the top of every loop body.
void countLoopIteration() {
    if (kLoopGuard) ++gLoopIterations;
}

// Called before closestHit with the class of its ray (shadow rays count as kTraversalClassShadow).
void countRayClass(uint rayClass) {
    if (kCountNodes) gTraversalClass = rayClass;
}

// Called for every BVH node fetched (test kTraversalTestNode) and every primitive or plane tested,
// by a ray of `rayClass`.
void countTraversal(uint rayClass, uint test) {
    if (kCountNodes) ++gTraversalTests[rayClass * kTraversalTestCount + test];
}

// The same for the ray closestHit is tracing.
void countClosestHitTest(uint test) {
    countTraversal(gTraversalClass, test);
}

// A shadow ray answered by its light's cached occluder (occluder_cache.glsl).
void countOccluderCacheHit() {
    if (kCountNodes) ++gOccluderCacheHits;
}

// The camera ray of the pixel, as the shader built it.
void probeCameraRay(vec3 direction) {
    if (kProbe) gProbe.direction = direction;
}

// The camera ray's closest hit: its distance and the point the shading used.
void probeCameraHit(float t, vec3 point) {
    if (!kProbe) return;
    gProbe.t = t;
    gProbe.point = point;
}

// A node of the ray tree at signature path `path` whose ray hit nothing.
void probeMiss(uint path) {
    if (kProbe) gProbe.signature += signatureNode(path, kSignatureMiss, 0u);
}

// A node whose ray hit surface `index` of `kind` (as HitRecord holds them: an index into
// primitives[] or planes[]), with these shadow-ray bits.
void probeHit(uint path, uint kind, uint index, uint shadowBits) {
    if (!kProbe) return;
    uint surface = kind == kSurfacePlane ? surfaceId(kSurfacePlane, index) : primitiveIdAt(index);
    gProbe.signature += signatureNode(path, surface, shadowBits);
}

// `rays` rays spawned at `origin` from hit point P: their offset |origin - P| in ulps of max|P_i|.
void probeSpawn(vec3 P, vec3 origin, uint rays) {
    if (!kProbe) return;
    vec3 a = abs(P);
    float m = max(a.x, max(a.y, a.z));
    float ulp = intBitsToFloat(floatBitsToInt(m) + 1) - m;
    float ulps = length(origin - P) / ulp;
    gSpawnsWithin += rays * uvec2(uint(ulps <= 8.0f), uint(ulps <= 64.0f));
}

// kRecordTree: whether this invocation traces the recorded sample, and the nodes it walked.
bool gRecording = false;
uint gRecorded = 0u;

// Called before the sample is traced.
void recordTreeFor(uvec2 pixel, uint sampleIndex) {
    if (kRecordTree) gRecording = (pixel.y << 16u | pixel.x) == kRecordPixel && sampleIndex == kRecordSample;
}

// A node the walk reached, with what it hit (t < 0: nothing) and, for a hit, its terms and the
// factors of its children (-1 at max_depth, where the shader does not compute them).
void recordTreeNode(vec3 origin, vec3 direction, float weight, float coefficient, uint kind, uint depth,
                    uint path, float t, uint surface, uint shadowBits, vec3 local, vec3 ambient, float kt,
                    float mirrorFactor, float refractFactor) {
    if (!kRecordTree || !gRecording) return;
    if (gRecorded < kRayTreeCapacity) {
        rayTree.nodes[gRecorded] = RayTreeRecord(origin, weight, direction, coefficient, local, t, ambient,
                                                 surface, kind, depth, path, shadowBits, kt, mirrorFactor,
                                                 refractFactor, 0u);
    }
    ++gRecorded;
}

// kRecordTree: one light's terms at the node being shaded (its record follows the shading, so
// its index is gRecorded), summed over the light's samples.
uint gLightsRecorded = 0u;
RayTreeLightRecord gLightTerm;

// Before a light's samples.
void recordLightBegin(uint light, bool area) {
    if (!kRecordTree || !gRecording) return;
    gLightTerm = RayTreeLightRecord(vec3(0.0f), 0.0f, vec3(0.0f), 0.0f, vec3(0.0f), 0.0f, gRecorded, light,
                                    uint(area), 0u, 0u, 0.0f, 0u, 0u);
}

// A point light behind the surface: its N·L (area lights record only the samples in front).
void recordLightBehind(float nDotL) {
    if (kRecordTree && gRecording && gLightTerm.area == 0u) gLightTerm.nDotL = nDotL;
}

// A light sample in front of the surface, with the values the shading computed for it.
void recordLightSample(float nDotL, float vDotR, float attenuation, vec3 transmittance, float w,
                       vec3 diffuse, vec3 specular) {
    if (!kRecordTree || !gRecording) return;
    ++gLightTerm.samplesInFront;
    if (transmittance != vec3(0.0f)) ++gLightTerm.samplesLit;
    gLightTerm.nDotL += nDotL;
    gLightTerm.vDotR += vDotR;
    gLightTerm.attenuation += attenuation;
    gLightTerm.transmittance += transmittance;
    gLightTerm.w += w;
    gLightTerm.diffuse += diffuse;
    gLightTerm.specular += specular;
}

// After a light's samples.
void recordLightEnd() {
    if (!kRecordTree || !gRecording) return;
    if (gLightsRecorded < kRayTreeLightCapacity) rayTree.lights[gLightsRecorded] = gLightTerm;
    ++gLightsRecorded;
}

// The surfaceId of hit surface `index` of `kind` as HitRecord holds them.
uint recordedSurface(uint kind, uint index) {
    if (!kRecordTree) return 0u;
    return kind == kSurfacePlane ? surfaceId(kSurfacePlane, index) : primitiveIdAt(index);
}

// After the sample: how many nodes it walked.
void storeRecordedTree() {
    if (kRecordTree && gRecording) {
        rayTree.count = gRecorded;
        rayTree.lightCount = gLightsRecorded;
    }
}

void storeProbe(uint slot) {
    probes[slot] = gProbe;
}

// Whether lavapipe's loop limiter ran out for this invocation: from then on every loop of it ends
// after its first iteration, so a loop that must run twice and ran once is the proof. Called
// after all the invocation's tracing. Its length is read from the frame, so no compiler can
// unroll it into straight code, which the limiter would not see.
bool loopLimiterSpent() {
    const uint length = frame.loopCanary;
    uint iterations = 0u;
    for (uint i = 0u; i < length; ++i) ++iterations;
    return iterations != length;
}

// At the invocation's end: adds the counts to RayCounters, summed per subgroup first where the
// device can. The loop limiter is shared by the lanes that run in lock step and counts every loop
// body it runs, those it runs with all lanes masked too (a loop reached in a branch no lane took
// runs once): the lanes' own counts miss those, so a subgroup is reported when its sum comes near
// the limit or when the canary finds the limiter spent (exact: a tree cut short is never let
// through, and the margin may refuse a render that would just have fitted).
void reportInstruments() {
    if (kProbe) {
        uvec2 spawns = kSubgroupCounters ? subgroupAdd(gSpawnsWithin) : gSpawnsWithin;
        if (!kSubgroupCounters || subgroupElect()) {
            if (spawns.x != 0u) atomicAdd(counters.spawnsWithin8Ulps, spawns.x);
            if (spawns.y != 0u) atomicAdd(counters.spawnsWithin64Ulps, spawns.y);
        }
    }
    if (!kLoopGuard && !kCountNodes) return;
    uint loops = gLoopIterations;
    uint nodes = 0u;
    for (uint c = 0u; kCountNodes && c < kTraversalClassCount; ++c) {
        nodes += gTraversalTests[c * kTraversalTestCount + kTraversalTestNode];
    }
    if (kSubgroupCounters) {
        if (kLoopGuard) loops = subgroupAdd(loops);
        if (kCountNodes) nodes = subgroupAdd(nodes);
        if (kCountNodes) gOccluderCacheHits = subgroupAdd(gOccluderCacheHits);
        for (uint i = 0u; kCountNodes && i < kTraversalClassCount * kTraversalTestCount; ++i) {
            gTraversalTests[i] = subgroupAdd(gTraversalTests[i]);
        }
        if (!subgroupElect()) return;
    } else if (kLoopGuard) {
        loops *= kWorkgroupSize * kWorkgroupSize;  // without subgroup sums: every lane alike
    }
    // The canary after the election: the limiter is the subgroup's, so one lane's canary reads it
    // for all (one loop of one lane: its cost is per subgroup either way, without a reduction).
    if (kLoopGuard && (loops >= kLoopGuardLimit || loopLimiterSpent())) atomicAdd(counters.loopLimit, 1u);
    if (kCountNodes && nodes != 0u) atomicAdd(counters.nodes, nodes);
    if (kCountNodes && gOccluderCacheHits != 0u) atomicAdd(counters.occluderCacheHits, gOccluderCacheHits);
    for (uint i = 0u; kCountNodes && i < kTraversalClassCount * kTraversalTestCount; ++i) {
        if (gTraversalTests[i] != 0u) atomicAdd(counters.tests[i], gTraversalTests[i]);
    }
}

#endif
