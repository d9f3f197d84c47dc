// gpu_types.h — THE definition of every buffer layout shared by the host and the shaders.
//
// Read by both g++ (namespace gpu, GLM types) and glslangValidator (plain GLSL). Rules, after
// std430 and Blender's GPU_shader_shared_utils:
//   * only vec4, or a vec3 followed by one 4-byte scalar; no mat3, no bool (use uint);
//   * explicit padN fields keep every struct a multiple of 16 bytes;
//   * float literals carry an f suffix;
//   * binding numbers, specialization-constant ids and the workgroup size come only from here.
// The ECLAIR_CHECK_* macros expand to static_asserts in C++ and to nothing in GLSL.

#ifndef ECLAIR_GPU_TYPES_H
#define ECLAIR_GPU_TYPES_H

#include "bvh_layout.h"
#include "path_signature.h"
#include "render_limits.h"
#include "shared_format.h"

#ifdef __cplusplus
#include <cstddef>
#include <glm/glm.hpp>
namespace gpu {
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
#define ECLAIR_STRUCT(name) struct alignas(16) name
#define ECLAIR_CHECK_SIZE(type, bytes) \
    static_assert(sizeof(type) == (bytes), #type " must be " #bytes " bytes"); \
    static_assert(sizeof(type) % 16 == 0, #type " must be a multiple of 16 bytes");
#define ECLAIR_CHECK_OFFSET(type, field, bytes) \
    static_assert(offsetof(type, field) == (bytes), #type "." #field " must be at byte " #bytes);
#else
#define ECLAIR_STRUCT(name) struct name
#define ECLAIR_CHECK_SIZE(type, bytes)
#define ECLAIR_CHECK_OFFSET(type, field, bytes)
#endif

// ---- Workgroup and binding numbers ---------------------------------------------------------

ECLAIR_CONST uint kWorkgroupSize = 8u;  // 8x8 invocations: one lavapipe task, two NVIDIA warps

ECLAIR_CONST uint kBindingFrame = 0u;       // FrameUniforms (one record)
ECLAIR_CONST uint kBindingMaterials = 1u;   // Material[]
// The four arrays marked [chunkable] hold, in the chunked variant of whitted.comp, the device
// addresses (uvec2 each) of their chunks instead of their records (scene_buffers.glsl).
ECLAIR_CONST uint kBindingPrimitives = 2u;  // Primitive[] in BVH leaf order [chunkable]
ECLAIR_CONST uint kBindingPlanes = 3u;      // Plane[]
ECLAIR_CONST uint kBindingPointLights = 4u; // PointLight[]
ECLAIR_CONST uint kBindingAreaLights = 5u;  // AreaLight[]
ECLAIR_CONST uint kBindingImage = 6u;       // vec4[] linear RGB radiance of one tile, row-major
ECLAIR_CONST uint kBindingCounters = 7u;    // RayCounters (atomic)
ECLAIR_CONST uint kBindingBvhNodes = 8u;    // BvhNode[] over the primitives, depth first, root at 0 [chunkable]
ECLAIR_CONST uint kBindingVertexNormals = 9u;  // VertexNormals[], indexed like Primitive[] [chunkable]
// Adaptive antialiasing, over the whole image (one record when not adaptive):
ECLAIR_CONST uint kBindingPixelSamples = 10u;  // PixelSamples[width * height], row-major
ECLAIR_CONST uint kBindingPixelLevels = 11u;   // uint[width * height]: highest level requested
ECLAIR_CONST uint kBindingWorkLists = 12u;     // uint[2 * width * height]: two lists of y << 16 | x
ECLAIR_CONST uint kBindingAdaptive = 13u;      // AdaptiveControl (counts, indirect arguments)
// Probes (`eclair stability`; one record unless kSpecProbe):
ECLAIR_CONST uint kBindingProbes = 14u;        // PixelProbe[] of one tile, row-major
ECLAIR_CONST uint kBindingPrimitiveIds = 15u;  // uint[], indexed like Primitive[]: surfaceId (path_signature.h) [chunkable]
// The image pass in two (kPassCameraHits, kPassShadeHits): one tile's camera hits (CameraHitList).
ECLAIR_CONST uint kBindingCameraHits = 16u;
ECLAIR_CONST uint kBindingCount = 17u;         // storage buffers: bindings 0 .. kBindingCount - 1
// The BVH nodes, primitives, materials, point lights and planes once more, each as a uniform
// texel buffer of RGBA32UI texels (kSpecRecordTexels; unchunked layouts only): lavapipe loads a
// storage buffer lane by lane, each component behind a branch, but fetches texels as gathers, and
// these are the traversal's and the shading's hottest loads. Bindings kBindingCount and up, in
// this order.
ECLAIR_CONST uint kBindingBvhNodeTexels = 17u;
ECLAIR_CONST uint kBindingPrimitiveTexels = 18u;
ECLAIR_CONST uint kBindingMaterialTexels = 19u;
ECLAIR_CONST uint kBindingPointLightTexels = 20u;
ECLAIR_CONST uint kBindingPlaneTexels = 21u;
ECLAIR_CONST uint kTexelBindingCount = 5u;
ECLAIR_CONST uint kTexelsPerBvhNode = 4u;     // sizeof(BvhNode) / 16
ECLAIR_CONST uint kTexelsPerPrimitive = 3u;   // sizeof(Primitive) / 16
ECLAIR_CONST uint kTexelsPerMaterial = 4u;    // sizeof(Material) / 16
ECLAIR_CONST uint kTexelsPerPointLight = 3u;  // sizeof(PointLight) / 16
ECLAIR_CONST uint kTexelsPerPlane = 2u;       // sizeof(Plane) / 16

// ---- Specialization constants: the scene's feature set --------------------------------------
// A feature the scene does not use is compiled out of the pipeline (the branch folds away).

ECLAIR_CONST uint kSpecShadows = 0u;             // bool: trace shadow rays
ECLAIR_CONST uint kSpecTransparentShadows = 1u;  // bool: shadow rays cross kt > 0 occluders
ECLAIR_CONST uint kSpecReflection = 2u;          // bool: some material has kr > 0
ECLAIR_CONST uint kSpecRefraction = 3u;          // bool: some material has kt > 0
ECLAIR_CONST uint kSpecPointLights = 4u;         // bool: the scene has point lights
ECLAIR_CONST uint kSpecAreaLights = 5u;          // bool: the scene has area lights
ECLAIR_CONST uint kSpecLightAttenuation = 6u;    // bool: some light has f(d) != 1
ECLAIR_CONST uint kSpecRayAttenuation = 7u;      // bool: render.ray_attenuation != [1,0,0]
ECLAIR_CONST uint kSpecFresnel = 8u;             // bool: some material uses W(theta)
ECLAIR_CONST uint kSpecSpecular = 9u;            // bool: some material has a highlight
ECLAIR_CONST uint kSpecStackSize = 10u;          // uint: entries of the pending-ray stack
ECLAIR_CONST uint kSpecSpheres = 11u;            // bool: the BVH holds spheres
ECLAIR_CONST uint kSpecTriangles = 12u;          // bool: the BVH holds triangles
ECLAIR_CONST uint kSpecCones = 13u;              // bool: the BVH holds open cones/cylinders
ECLAIR_CONST uint kSpecSmoothNormals = 14u;      // bool: some triangle has vertex normals
ECLAIR_CONST uint kSpecSubgroupCounters = 15u;   // bool: sum ray counts per subgroup first
ECLAIR_CONST uint kSpecSampling = 16u;           // bool: antialiasing samples (else pixel centres)
ECLAIR_CONST uint kSpecPass = 17u;               // uint: which pass this pipeline runs (kPass*)
ECLAIR_CONST uint kSpecLoopGuard = 18u;          // bool: count loop iterations (lavapipe's limit)
ECLAIR_CONST uint kSpecNaive = 19u;              // uint: kNaive* bits, robust techniques swapped out
ECLAIR_CONST uint kSpecCountNodes = 20u;         // bool: count BVH node visits (RayCounters::nodes)
ECLAIR_CONST uint kSpecProbe = 21u;              // bool: write each pixel's PixelProbe (no image)
ECLAIR_CONST uint kSpecLayer = 22u;              // uint: kLayer*: this pass renders that layer, not the image
ECLAIR_CONST uint kSpecRecordTree = 23u;        // bool: record one sample's ray tree (RayTreeLog)
ECLAIR_CONST uint kSpecRecordPixel = 24u;       // uint: kSpecRecordTree's pixel, y << 16 | x
ECLAIR_CONST uint kSpecRecordSample = 25u;      // uint: kSpecRecordTree's sample index
ECLAIR_CONST uint kSpecCoherence = 26u;        // uint: kCoherence* bits, how coherent rays are traced
ECLAIR_CONST uint kSpecOccluderCache = 27u;    // bool: shadow rays test their light's cached occluder first
ECLAIR_CONST uint kSpecRecordTexels = 28u;     // bool: BVH nodes and primitives fetched as texels
ECLAIR_CONST uint kSpecPlanes = 29u;          // bool: the scene has planes (their loops run masked on lavapipe)
ECLAIR_CONST uint kSpecSampleLanes = 30u;     // uint: adaptive refinement: the most lanes that trace one pixel's consecutive samples (1: one)
ECLAIR_CONST uint kSpecDetectMode = 31u;      // uint: adaptive_detect.comp: kDetectBase or kDetectPropagate, a pipeline each
ECLAIR_CONST uint kSpecCount = 32u;
// kSpecCoherence's bits: each 8x8 workgroup's pixels in Morton order (a subgroup of 8 covers
// 4x2 pixels, not a row of 8); a subgroup's camera rays traverse as one packet (packet_traversal.glsl);
// shadow rays' walks test the leaves they enter in batches, not in the node step that enters
// them; closest-hit walks do too; batches are filled speculatively, until every lane of the
// subgroup holds a leaf (ray_hit.glsl, "Leaves in batches"; needs subgroup vote).
ECLAIR_CONST uint kCoherenceMorton = 1u;
ECLAIR_CONST uint kCoherencePacket = 2u;
ECLAIR_CONST uint kCoherenceShadowLeafBatches = 4u;
ECLAIR_CONST uint kCoherenceSpeculativeLeaves = 8u;
ECLAIR_CONST uint kCoherenceClosestLeafBatches = 16u;
ECLAIR_CONST uint kCoherenceClosestLeavesQueued = 32u;
ECLAIR_CONST uint kCoherenceShadowLeavesQueued = 64u;
ECLAIR_CONST uint kCoherenceBits = 127u;  // every bit above

// Layers a pass can render instead of the image (`render --aov`, scene/render_layers.h): the term
// layers, which sum to the image (a clamped sample's terms scaled alike), then the camera ray's
// first hit (0 for a miss). kLayerAmbient + i is RenderLayer i.
ECLAIR_CONST uint kLayerImage = 0u;
ECLAIR_CONST uint kLayerAmbient = 1u;     // the camera node's (1 - kt) ka Sd Ia
ECLAIR_CONST uint kLayerDiffuse = 2u;     // the camera node's (1 - kt) diffuse sum
ECLAIR_CONST uint kLayerSpecular = 3u;    // the camera node's (1 - kt) specular sum
ECLAIR_CONST uint kLayerReflection = 4u;  // what the camera node's mirror child brought (also on TIR)
ECLAIR_CONST uint kLayerRefraction = 5u;  // what its refracted child brought
ECLAIR_CONST uint kLayerBackground = 6u;  // a camera ray that missed
ECLAIR_CONST uint kLayerDepth = 7u;       // distance to the first hit
ECLAIR_CONST uint kLayerNormal = 8u;      // its shading normal, facing the camera
ECLAIR_CONST uint kLayerAlbedo = 9u;      // its material's Sd

// The cheaper, naive alternatives of the robust techniques, for `eclair stability` to measure
// what robustness costs and buys; 0 (every technique robust) everywhere else.
ECLAIR_CONST uint kNaiveSphere = 1u;        // textbook quadratic b^2 - 4ac for spheres
ECLAIR_CONST uint kNaiveOffset = 2u;        // fixed spawn offset kRayEpsilon, no error bound
ECLAIR_CONST uint kNaiveSlab = 4u;          // slab test without the 1 + 2 gamma(3) far scale
ECLAIR_CONST uint kNaiveRefinement = 8u;    // no Newton step on sphere and cone hits
ECLAIR_CONST uint kNaiveTriangle = 16u;     // Moller-Trumbore triangles instead of watertight WBW
ECLAIR_CONST uint kNaiveBruteForce = 32u;   // test every primitive, no BVH (the oracle for S8)
ECLAIR_CONST uint kNaiveInverse = 64u;      // plain 1 / d in the slab test (IEEE infinities, 0 * inf)
ECLAIR_CONST uint kNaiveCone = 128u;        // cone quadratic about the ray origin (|o - base|^2 - r^2)
ECLAIR_CONST uint kNaiveScaledOffset = 256u;  // the former spawn offset kRayEpsilon (1 + max|P|), no error bound
ECLAIR_CONST uint kNaiveWorldCoordinates = 512u;  // host: records in world coordinates, not camera-relative

// A subgroup whose lanes' loop iterations add up to this many is reported: lavapipe ends all
// loops of the lanes it runs in lock step once their shared count reaches 65,535. The lanes'
// own counts miss the loop bodies lavapipe runs with every lane masked, so this sum alone can
// let a cut-short tree through; the canary loop (instruments.glsl, loopLimiterSpent) is the
// exact check, this one the margin for a device whose limit is not one shared count.
ECLAIR_CONST uint kLoopGuardLimit = 60000u;
// The canary's length, FrameUniforms::loopCanary: a loop that must run this many times and that
// lavapipe, its limiter spent, ends after one.
ECLAIR_CONST uint kLoopCanaryIterations = 2u;

// Passes of whitted.comp: tiles of samples averaged into `radiance` (no AA, uniform), the
// adaptive base pass (tiles, into PixelSamples), and an adaptive refinement level (a work list,
// dense blocks' pixels in it too). (3 was level 1's dense pass, until session 13.)
ECLAIR_CONST uint kPassImage = 0u;
ECLAIR_CONST uint kPassAdaptiveBase = 1u;
ECLAIR_CONST uint kPassAdaptiveRefine = 2u;
// kPassImage in two dispatches where the host asks (GpuRenderOptions::cameraHitsFirst; CPU
// devices): the camera rays of the tile, each miss stored as kPassImage stores it and each hit
// listed (CameraHitList), then, over the list, the rest of each hit pixel's ray tree. lavapipe
// runs both sides of every branch for all 8 lanes of a subgroup (masked, no jump), so in one
// dispatch a pixel of sky pays for the shading and the shadow rays of its neighbours; split,
// it pays for a camera ray only. The image is kPassImage's, bit for bit.
ECLAIR_CONST uint kPassCameraHits = 4u;
ECLAIR_CONST uint kPassShadeHits = 5u;

// Modes of adaptive_detect.comp (kSpecDetectMode): a pipeline each, as lavapipe runs both sides
// of a branch on a push constant, and the propagation's neighbour loop (unrolled: 100 lane-by-lane
// loads and atomics) cost the base detection 8,000 instructions a subgroup of 8 pixels.
ECLAIR_CONST uint kDetectBase = 0u;       // every pixel after the base pass
ECLAIR_CONST uint kDetectPropagate = 1u;  // the pixels of a work list after a refinement level

// Work-list items per refinement workgroup (8 x 8 invocations).
ECLAIR_CONST uint kListGroupSize = 64u;

// PixelSamples::flags: three bits, and above kPixelStepShift the samples the pixel's refinement
// in this level stops at (stepped refinement, render_limits.h; 0: the level's target).
ECLAIR_CONST uint kPixelHashMismatch = 1u;  // the samples' ray-tree hashes differ
ECLAIR_CONST uint kPixelDense = 2u;         // in a dense block: refined to kDenseSpp at most
ECLAIR_CONST uint kPixelThinFeature = 4u;   // may show a thin feature: refined to kThinFeatureSpp at least
// pixelLevels[i] before the base detection: this bit where pixel i may show a thin feature
// (the host fills host/scene/thin_features.h's spans with it); the detection clears it.
ECLAIR_CONST uint kLevelThinFeature = 0x80000000u;
ECLAIR_CONST uint kPixelFlagBits = 0xFFFFu;
ECLAIR_CONST uint kPixelStepShift = 16u;

// The pending-ray stack holds at most max_depth + 1 entries (one pending sibling per level plus
// the two children of the deepest node); the host refuses deeper trees.
ECLAIR_CONST uint kMaxStackSize = 32u;

// BVH traversal pushes at most one far child per interior level; the host refuses deeper trees.
ECLAIR_CONST uint kBvhStackSize = 64u;

// Primitive::tag packs the primitive kind (bits 30-31), the smooth-normal flag of a triangle
// (bit 29) and the material index (bits 0-28).
ECLAIR_CONST uint kPrimitiveSphere = 0u;
ECLAIR_CONST uint kPrimitiveTriangle = 1u;
ECLAIR_CONST uint kPrimitiveCone = 2u;
ECLAIR_CONST uint kPrimitiveKindShift = 30u;
ECLAIR_CONST uint kPrimitiveSmoothBit = 0x20000000u;
ECLAIR_CONST uint kPrimitiveMaterialMask = 0x1FFFFFFFu;
#ifdef __cplusplus
static_assert(kPrimitiveSphere < kSurfacePlane && kPrimitiveTriangle < kSurfacePlane &&
              kPrimitiveCone < kSurfacePlane, "a primitive kind is a surface kind (surfaceId) other than a plane's");
#endif

// ---- Ray spawning -----------------------------------------------------------------------------
// A spawned ray starts off its surface by its hit point's error bound (spawn_offset.glsl), whose
// gamma(n) factors count roundings of u = 2^-24. kRayEpsilon is only the naive offsets' scale.
ECLAIR_CONST float kFloatUnitRoundoff = 5.9604645e-08f;  // 2^-24
ECLAIR_CONST float kRayEpsilon = 1.0e-4f;

// ---- Buffer records ----------------------------------------------------------------------------

// Per-frame constants. The camera is stored pre-scaled: a pixel's direction is
// normalize(axisW + sx * axisU + sy * axisV) with sx, sy in [-1, 1].
ECLAIR_STRUCT(FrameUniforms) {
    vec4 eye;             //  0: camera position (xyz)
    vec4 axisU;           // 16: u * tan(fov/2) * (W/H)
    vec4 axisV;           // 32: v * tan(fov/2)
    vec4 axisW;           // 48: viewing direction w
    vec4 background;      // 64: colour of rays that hit nothing (rgb)
    vec4 ambient;         // 80: Ia (rgb)
    vec3 rayAttenuation;  // 96: a0, a1, a2 of the child-ray f(d)
    float minWeight;      // 108: a child ray is traced only while its weight >= minWeight
    uint width;           // 112
    uint height;          // 116
    uint maxDepth;        // 120: primary rays have depth 0
    uint primitiveCount;  // 124: bounded primitives, in the BVH
    uint planeCount;      // 128
    uint pointLightCount; // 132
    uint areaLightCount;  // 136
    uint bvhNodeCount;    // 140: 0 when the scene has no bounded primitives
    uint samplesPerPixel; // 144: kPassImage: samples averaged per pixel; adaptive: base samples
    uint sampleSeed;      // 148: scrambles the sample positions
    float aaThreshold;    // 152: adaptive: sRGB per-channel difference that refines
    uint recordChunkShift; // 156: chunked records (record_layout.h): 2^shift records per chunk
    uint loopCanary;      // 160: kLoopCanaryIterations, read at run time so that no compiler unrolls the canary
    uint aaStepDivisor;   // 164: adaptive: kStepDivisor, 0 without stepped refinement (render_limits.h)
    uint aaThinFeatures;  // 168: adaptive: 1 when the frame lists thin-feature pixels, marked kLevelThinFeature in pixelLevels (thin_features.h)
    uint pad2;            // 172
};
ECLAIR_CHECK_SIZE(FrameUniforms, 176)
ECLAIR_CHECK_OFFSET(FrameUniforms, loopCanary, 160)
ECLAIR_CHECK_OFFSET(FrameUniforms, aaStepDivisor, 164)
ECLAIR_CHECK_OFFSET(FrameUniforms, aaThinFeatures, 168)
ECLAIR_CHECK_OFFSET(FrameUniforms, samplesPerPixel, 144)
ECLAIR_CHECK_OFFSET(FrameUniforms, rayAttenuation, 96)
ECLAIR_CHECK_OFFSET(FrameUniforms, minWeight, 108)
ECLAIR_CHECK_OFFSET(FrameUniforms, width, 112)
ECLAIR_CHECK_OFFSET(FrameUniforms, areaLightCount, 136)
ECLAIR_CHECK_OFFSET(FrameUniforms, recordChunkShift, 156)

// Phong material with the ray-tree coefficients, 64 bytes.
ECLAIR_STRUCT(Material) {
    vec3 diffuse;     //  0: Sd (rgb)
    float kd;         // 12
    vec3 specular;    // 16: Ss (rgb)
    float ks;         // 28
    float ka;         // 32
    float shininess;  // 36: Phong exponent n
    float kr;         // 40: mirror coefficient
    float kt;         // 44: transmission coefficient
    float ior;        // 48: index of refraction inside the object (outside is 1)
    float fresnelF0;  // 52: ((ior - 1) / (ior + 1))^2, used when fresnel != 0
    uint fresnel;     // 56: 1 = W(theta) by Schlick instead of constant ks
    uint pad0;        // 60
};
ECLAIR_CHECK_SIZE(Material, 64)
ECLAIR_CHECK_OFFSET(Material, specular, 16)
ECLAIR_CHECK_OFFSET(Material, ka, 32)
ECLAIR_CHECK_OFFSET(Material, ior, 48)
ECLAIR_CHECK_OFFSET(Material, fresnel, 56)

// A bounded primitive, 48 bytes, in BVH leaf order so a leaf is a contiguous range. By kind:
//   sphere:   a = centre,       b = (radius, 0, 0, 0),  c = 0
//   triangle: a = vertex 0,     b = (vertex 1, 0),      c = (vertex 2, 0)   (exact vertices, so
//             triangles sharing an edge evaluate it identically: watertight)
//   cone:     a = base centre,  b = (unit axis, length), c = (base radius, apex radius, start, end):
//             hits with start <= axial distance <= end belong to it (0 and length for a whole cone;
//             a piece of a split cone holds a range, scene/bvh_references.h)
ECLAIR_STRUCT(Primitive) {
    vec3 a;    //  0
    uint tag;  // 12: kind << 30 | smooth bit | material
    vec4 b;    // 16
    vec4 c;    // 32
};
ECLAIR_CHECK_SIZE(Primitive, 48)
ECLAIR_CHECK_OFFSET(Primitive, tag, 12)
ECLAIR_CHECK_OFFSET(Primitive, b, 16)
ECLAIR_CHECK_OFFSET(Primitive, c, 32)

// Unit vertex normals of a smooth triangle (w unused), 48 bytes; bound only when the scene has
// smooth triangles, then one record per primitive.
ECLAIR_STRUCT(VertexNormals) {
    vec4 n0;  //  0
    vec4 n1;  // 16
    vec4 n2;  // 32
};
ECLAIR_CHECK_SIZE(VertexNormals, 48)

// Infinite plane through `point`; `normal` is unit length and points to the outside.
ECLAIR_STRUCT(Plane) {
    vec3 point;     //  0
    uint material;  // 12
    vec3 normal;    // 16
    float pad0;     // 28
};
ECLAIR_CHECK_SIZE(Plane, 32)
ECLAIR_CHECK_OFFSET(Plane, material, 12)
ECLAIR_CHECK_OFFSET(Plane, normal, 16)

// Point light with distance attenuation f(d) = min(1, 1 / (a0 + a1 d + a2 d^2)), 48 bytes.
ECLAIR_STRUCT(PointLight) {
    vec3 position;     //  0
    float pad0;        // 12
    vec3 intensity;    // 16: Il (rgb)
    float pad1;        // 28
    vec3 attenuation;  // 32: a0, a1, a2
    float pad2;        // 44
};
ECLAIR_CHECK_SIZE(PointLight, 48)
ECLAIR_CHECK_OFFSET(PointLight, intensity, 16)
ECLAIR_CHECK_OFFSET(PointLight, attenuation, 32)

// Parallelogram light sampled as samplesU x samplesV point lights at the cell centres, each of
// intensity sampleIntensity (the light's intensity divided by the sample count), 80 bytes.
ECLAIR_STRUCT(AreaLight) {
    vec3 corner;           //  0
    uint samplesU;         // 12
    vec3 edgeU;            // 16
    uint samplesV;         // 28
    vec3 edgeV;            // 32
    float pad0;            // 44
    vec3 sampleIntensity;  // 48
    float pad1;            // 60
    vec3 attenuation;      // 64
    float pad2;            // 76
};
ECLAIR_CHECK_SIZE(AreaLight, 80)
ECLAIR_CHECK_OFFSET(AreaLight, samplesU, 12)
ECLAIR_CHECK_OFFSET(AreaLight, samplesV, 28)
ECLAIR_CHECK_OFFSET(AreaLight, sampleIntensity, 48)
ECLAIR_CHECK_OFFSET(AreaLight, attenuation, 64)

// Two-child-box BVH node (Aila and Laine), 64 bytes: the boxes of both children, with leaf
// ranges packed into the child references (bvh_layout.h) so a leaf never costs a node fetch.
ECLAIR_STRUCT(BvhNode) {
    vec3 leftMin;   //  0
    uint leftRef;   // 12
    vec3 leftMax;   // 16
    uint rightRef;  // 28
    vec3 rightMin;  // 32
    uint pad0;      // 44
    vec3 rightMax;  // 48
    uint pad1;      // 60
};
ECLAIR_CHECK_SIZE(BvhNode, 64)
ECLAIR_CHECK_OFFSET(BvhNode, leftRef, 12)
ECLAIR_CHECK_OFFSET(BvhNode, rightRef, 28)
ECLAIR_CHECK_OFFSET(BvhNode, rightMax, 48)
#ifdef __cplusplus
static_assert(sizeof(BvhNode) == 16 * kTexelsPerBvhNode && sizeof(Primitive) == 16 * kTexelsPerPrimitive &&
                  sizeof(Material) == 16 * kTexelsPerMaterial && sizeof(PointLight) == 16 * kTexelsPerPointLight &&
                  sizeof(Plane) == 16 * kTexelsPerPlane,
              "scene_buffers.glsl reads these records as whole RGBA32UI texels");
#endif

// Traversal counts (kSpecCountNodes): per ray class, BVH nodes fetched and primitive tests by kind.
// Secondary rays are the reflected and refracted ones.
ECLAIR_CONST uint kTraversalClassCamera = 0u;
ECLAIR_CONST uint kTraversalClassShadow = 1u;
ECLAIR_CONST uint kTraversalClassSecondary = 2u;
ECLAIR_CONST uint kTraversalClassCount = 3u;
ECLAIR_CONST uint kTraversalTestNode = 0u;
ECLAIR_CONST uint kTraversalTestSphere = 1u;
ECLAIR_CONST uint kTraversalTestTriangle = 2u;
ECLAIR_CONST uint kTraversalTestCone = 3u;
ECLAIR_CONST uint kTraversalTestPlane = 4u;
ECLAIR_CONST uint kTraversalTestCount = 5u;

// Rays traced, by kind; the shader adds each invocation's counts once at its end.
ECLAIR_STRUCT(RayCounters) {
    uint camera;     //  0
    uint shadow;     //  4
    uint reflected;  //  8: includes mirror rays that replace a totally reflected refraction
    uint refracted;  // 12
    uint loopLimit;  // 16: invocations that came near the device's loop limit (kLoopGuardLimit)
    uint nodes;      // 20: BVH nodes visited, when kSpecCountNodes
    uint spawnsWithin8Ulps;   // 24: probes: spawned rays whose offset is <= 8 ulps of max|P_i|
    uint spawnsWithin64Ulps;  // 28: probes: ... <= 64 ulps
    uint tests[kTraversalClassCount * kTraversalTestCount];  // 32: [class * kTraversalTestCount + test], when kSpecCountNodes
    uint occluderCacheHits;  // 92: shadow rays answered by the occluder cache, when kSpecCountNodes
};
ECLAIR_CHECK_SIZE(RayCounters, 96)
ECLAIR_CHECK_OFFSET(RayCounters, occluderCacheHits, 92)
ECLAIR_CHECK_OFFSET(RayCounters, tests, 32)

// One pixel's samples so far (adaptive antialiasing), 48 bytes. Samples are clamped to [0, 1];
// the sums of their sRGB encodings and of its squares give the standard error of the mean.
ECLAIR_STRUCT(PixelSamples) {
    vec3 sum;          //  0: sum of the clamped linear samples
    uint count;        // 12
    vec3 srgbSum;      // 16: sum of the samples' sRGB encodings
    uint hash;         // 28: ray-tree hash of sample 0
    vec3 srgbSquares;  // 32: sum of their squares
    uint flags;        // 44: kPixelHashMismatch, kPixelDense; the step cap << kPixelStepShift
};
ECLAIR_CHECK_SIZE(PixelSamples, 48)
ECLAIR_CHECK_OFFSET(PixelSamples, count, 12)
ECLAIR_CHECK_OFFSET(PixelSamples, hash, 28)
ECLAIR_CHECK_OFFSET(PixelSamples, flags, 44)

// A VkDispatchIndirectCommand, padded to 16 bytes.
ECLAIR_STRUCT(DispatchCommand) {
    uint x;    // 0
    uint y;    // 4
    uint z;    // 8
    uint pad;  // 12
};
ECLAIR_CHECK_SIZE(DispatchCommand, 16)

// The lane counts a refinement dispatch may give a pixel: 1, 2, 4, ..., 64 (at most
// kSpecSampleLanes, which is one of them); AdaptiveControl holds a dispatch for each.
ECLAIR_CONST uint kLaneCounts = 7u;

// Adaptive work-list counts and the indirect dispatches over the current list, 176 bytes.
ECLAIR_STRUCT(AdaptiveControl) {
    uint listCount[2];    //  0: items in work list 0 and 1
    uint denseBlocks;     //  8: dense blocks the base detection found (the statistics)
    uint pad1;            // 12
    uint dispatchX;       // 16: a VkDispatchIndirectCommand over the list just built
    uint dispatchY;       // 20
    uint dispatchZ;       // 24
    uint pad2;            // 28
    uint levelPixels[kMaxAdaptiveLevels];  // 32: pixels listed for refinement level 1, 2, ...
    // 64: the refinement's dispatch over the list, 2^i invocations per listed pixel
    DispatchCommand refineDispatch[kLaneCounts];
};
ECLAIR_CHECK_SIZE(AdaptiveControl, 176)
ECLAIR_CHECK_OFFSET(AdaptiveControl, denseBlocks, 8)
ECLAIR_CHECK_OFFSET(AdaptiveControl, dispatchX, 16)
ECLAIR_CHECK_OFFSET(AdaptiveControl, refineDispatch, 64)

// One camera ray of kPassCameraHits that hit, 48 bytes: its direction and closest hit, as
// kPassShadeHits takes them up, and the pixel's slot in the tile (y * extent.x + x).
ECLAIR_STRUCT(CameraHit) {
    vec3 direction;  //  0: the camera ray's unit direction (origin FrameUniforms::eye)
    float t;         // 12: closest-hit distance
    vec3 weights;    // 16: barycentric weights of a triangle hit
    uint slot;       // 28: the pixel in the tile, row-major
    uint kind;       // 32: kPrimitive* or kSurfacePlane
    uint index;      // 36: into primitives[] or planes[]
    uint pad0;       // 40
    uint pad1;       // 44
};
ECLAIR_CHECK_SIZE(CameraHit, 48)
ECLAIR_CHECK_OFFSET(CameraHit, slot, 28)
ECLAIR_CHECK_OFFSET(CameraHit, kind, 32)

// The head of the camera hit list (binding kBindingCameraHits, followed by the CameraHit
// records): kPassCameraHits appends at `count`; camera_hit_args.comp turns it into the indirect
// dispatch over the list, moves it to `listed` (what kPassShadeHits reads) and empties the list
// for the next sample.
ECLAIR_STRUCT(CameraHitHead) {
    uint dispatchX;  //  0: a VkDispatchIndirectCommand over the listed hits
    uint dispatchY;  //  4
    uint dispatchZ;  //  8
    uint count;      // 12: hits appended by the camera pass running now
    uint listed;     // 16: hits of the list the shading pass reads
    uint pad0;       // 20
    uint pad1;       // 24
    uint pad2;       // 28
};
ECLAIR_CHECK_SIZE(CameraHitHead, 32)
ECLAIR_CHECK_OFFSET(CameraHitHead, count, 12)
ECLAIR_CHECK_OFFSET(CameraHitHead, listed, 16)

// What the stability suite reads of a pixel's centre ray instead of its colour, 32 bytes: the
// camera ray as the shader built it, the distance and point of its closest hit as the shader
// found them, and the ray tree's path signature (path_signature.h), comparable across backends.
ECLAIR_STRUCT(PixelProbe) {
    vec3 direction;  //  0: the camera ray's unit direction (its origin is FrameUniforms::eye)
    float t;         // 12: closest-hit distance; -1 for a miss
    vec3 point;      // 16: the hit point the shading used (refined for spheres and cones)
    uint signature;  // 28: sum of signatureNode over the ray tree's nodes
};
ECLAIR_CHECK_SIZE(PixelProbe, 32)
ECLAIR_CHECK_OFFSET(PixelProbe, t, 12)
ECLAIR_CHECK_OFFSET(PixelProbe, signature, 28)
ECLAIR_CHECK_OFFSET(AdaptiveControl, levelPixels, 32)

// One node of the ray tree recorded for `eclair explain` (kSpecRecordTree), 96 bytes, in the
// order the shader walks the tree. Positions are camera-relative as the records are.
ECLAIR_STRUCT(RayTreeRecord) {
    vec3 origin;          //  0
    float weight;         // 12: the min_weight product along the path
    vec3 direction;       // 16
    float coefficient;    // 28: the factor the node's intensity enters the pixel with, f(d) included
    vec3 local;           // 32: the local colour (ambient + lights)
    float t;              // 44: closest-hit distance; -1 for a miss
    vec3 ambient;         // 48: ka Sd * Ia
    uint surface;         // 60: surfaceId of the hit (path_signature.h); kSignatureMiss for a miss
    uint kind;            // 64: 0 camera, 1 reflected (mirror or TIR), 2 refracted
    uint depth;           // 68
    uint path;            // 72: signature path (path_signature.h)
    uint shadowBits;      // 76: bit i: light i's shadow ray blocked
    float kt;             // 80
    float mirrorFactor;   // 84: (1 - kt) kr, plus kt on total internal reflection; -1 at max_depth (not computed)
    float refractFactor;  // 88: kt, 0 on total internal reflection; -1 at max_depth
    uint pad0;            // 92
};
ECLAIR_CHECK_SIZE(RayTreeRecord, 96)
ECLAIR_CHECK_OFFSET(RayTreeRecord, t, 44)
ECLAIR_CHECK_OFFSET(RayTreeRecord, surface, 60)
ECLAIR_CHECK_OFFSET(RayTreeRecord, kt, 80)

// Nodes one recorded tree holds: a whole tree of depth 5 (2^6 - 1); deeper nodes are counted, not kept.
ECLAIR_CONST uint kRayTreeCapacity = 63u;

// One light's terms at one recorded node, 80 bytes: sums over the light's samples in front of the
// surface (one for a point light; the host takes the means the CPU tree shows). A point light behind
// the surface has samplesInFront 0 and nDotL its (non-positive) N·L.
ECLAIR_STRUCT(RayTreeLightRecord) {
    vec3 transmittance;   //  0: shadow ray's RGB transmittance (1 unblocked, 0 blocked)
    float nDotL;          // 12
    vec3 diffuse;         // 16: f(d) Il T kd Sd (N·L)
    float vDotR;          // 28: min(V·R, 1)
    vec3 specular;        // 32: f(d) Il T W Ss (V·R)^n
    float attenuation;    // 44: f(d)
    uint node;            // 48: index into RayTreeLog::nodes
    uint light;           // 52: into the point lights, or the area lights when area != 0
    uint area;            // 56
    uint samplesInFront;  // 60
    uint samplesLit;      // 64: samples in front whose shadow ray let some light through
    float w;              // 68: ks, or W(theta) with Fresnel
    uint pad0;            // 72
    uint pad1;            // 76
};
ECLAIR_CHECK_SIZE(RayTreeLightRecord, 80)
ECLAIR_CHECK_OFFSET(RayTreeLightRecord, diffuse, 16)
ECLAIR_CHECK_OFFSET(RayTreeLightRecord, specular, 32)
ECLAIR_CHECK_OFFSET(RayTreeLightRecord, node, 48)
ECLAIR_CHECK_OFFSET(RayTreeLightRecord, w, 68)

// Light terms one recorded tree holds (nodes x lights); more are counted, not kept.
ECLAIR_CONST uint kRayTreeLightCapacity = 256u;

// The recorded tree (binding kBindingProbes, aliased: a pipeline records a tree or probes, never both).
ECLAIR_STRUCT(RayTreeLog) {
    uint count;       //  0: nodes walked (may exceed kRayTreeCapacity)
    uint lightCount;  //  4: light terms recorded (may exceed kRayTreeLightCapacity)
    uint pad1;        //  8
    uint pad2;        // 12
    RayTreeRecord nodes[kRayTreeCapacity];                // 16
    RayTreeLightRecord lights[kRayTreeLightCapacity];     // 16 + 96 * 63
};
ECLAIR_CHECK_SIZE(RayTreeLog, 16 + 96 * 63 + 80 * 256)
ECLAIR_CHECK_OFFSET(RayTreeLog, nodes, 16)
ECLAIR_CHECK_OFFSET(RayTreeLog, lights, 16 + 96 * 63)

// Push constants: the tile of pixels one dispatch covers, or the work list it reads.
ECLAIR_STRUCT(TilePush) {
    uvec2 origin;        //  0: first pixel (x, y) of the tile
    uvec2 extent;        //  8: tile size in pixels
    uint listIn;         // 16: refinement / propagation: the work list read (0 or 1)
    uint groupRowStride; // 20: whitted.comp tiles: workgroup row r covers row (r * stride) % rows, a stride
                         //     coprime to the rows (frame_plan.h, groupRowStride); 0 or 1: in order
    uint level;          // 24: the level being refined / detected after (0 = base)
    uint sampleIndex;    // 28: whitted.comp: the one sample each invocation traces (refinement: the first
                         //     of its pixel's sampleLanes consecutive samples, the invocation's lane adds)
    uint nextTarget;     // 32: propagation: the samples of the level the list is built for
    uint denseSpp;       // 36: adaptive: the most samples a dense block's pixel gets (0: no dense blocks)
    uint levelTarget;    // 40: refinement: the level's samples (a dense block's pixel: denseSpp at most)
    uint sampleLanes;    // 44: refinement: the lanes (consecutive samples) a pixel takes in this
                         //     dispatch, a power of 2 up to kSpecSampleLanes (0 counts as 1)
};
ECLAIR_CHECK_SIZE(TilePush, 48)
ECLAIR_CHECK_OFFSET(TilePush, groupRowStride, 20)
ECLAIR_CHECK_OFFSET(TilePush, denseSpp, 36)
ECLAIR_CHECK_OFFSET(TilePush, levelTarget, 40)
ECLAIR_CHECK_OFFSET(TilePush, sampleLanes, 44)

#ifdef __cplusplus
}  // namespace gpu
#endif

#undef ECLAIR_STRUCT
#undef ECLAIR_CHECK_SIZE
#undef ECLAIR_CHECK_OFFSET

#endif  // ECLAIR_GPU_TYPES_H
