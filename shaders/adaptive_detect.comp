#version 450
// adaptive_detect.comp — decides which pixels adaptive antialiasing refines next, and appends
// them to a work list (compaction on the GPU: no readback between levels).
//
// Two pixels disagree when their mean colours differ by more than the threshold in some sRGB
// channel or when their first samples' ray-tree hashes differ. A pixel is uncertain while the
// standard error of its mean exceeds half the threshold in some sRGB channel.
//   kDetectBase, over every pixel: list a pixel when it is uncertain, its samples' hashes
//     differ, it disagrees with one of its 8 neighbours (both sides of an edge), or it may show
//     a thin feature (the host marks those in pixelLevels: render_limits.h, kThinFeatureSpp).
//     Each workgroup is one block of the image grid (render_limits.h): when it lists at least
//     kDenseBlockListed pixels (and tile.denseSpp is not 0), every pixel of it is marked dense
//     and listed; a dense pixel is refined as any other but to tile.denseSpp samples at most.
//   kDetectPropagate, over the pixels just refined: list a pixel again while it is uncertain
//     (a thin feature's pixel: also while below kThinFeatureSpp) and below the next level's
//     target (a dense pixel's: tile.denseSpp at most; its own error
//     decides how far it goes), and list the neighbours it now disagrees with that were never
//     refined, or, when its own samples' hashes differ, that were refined at an earlier level
//     (propagation finds what the base samples missed; the sweep-up levels bring those to max_spp).
//     A pixel listed again after a level of its own whose samples agree is refined to twice its
//     samples only (stepped refinement, render_limits.h): list() leaves that cap in its flags.
// pixelLevels[i] holds the highest level pixel i was listed for; atomicMax lists it only once.
// Both modes see only the region tile.origin + [0, tile.extent) (a cropped render's window and
// its halo): pixels outside it count as outside the image.
#extension GL_GOOGLE_include_directive : require

#include "scene_buffers.glsl"
#include "srgb.glsl"

layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize, local_size_z = 1) in;

layout(constant_id = kSpecDetectMode) const uint kDetectMode = kDetectBase;

shared uint blockListed;  // kDetectBase: pixels of this workgroup's block listed by the rules

vec3 srgbMean(PixelSamples p) { return srgbEncode(p.sum / float(max(p.count, 1u))); }

// The squared standard error of p's sRGB mean in its noisiest channel (p.count >= 2).
float squaredError(PixelSamples p) {
    float n = float(p.count);
    vec3 mean = p.srgbSum / n;
    vec3 variance = max(vec3(0.0f), (p.srgbSquares - p.srgbSum * mean) / (n - 1.0f));
    vec3 e = variance / n;
    return max(e.x, max(e.y, e.z));
}

bool uncertain(PixelSamples p) {
    return p.count >= 2u && squaredError(p) > 0.25f * frame.aaThreshold * frame.aaThreshold;
}

// Stepped refinement (render_limits.h): one ray tree, the standard error within threshold / kStepDivisor.
bool samplesAgree(PixelSamples p) {
    const float bound = frame.aaThreshold / float(frame.aaStepDivisor);
    return (p.flags & kPixelHashMismatch) == 0u && (p.count < 2u || squaredError(p) <= bound * bound);
}

uint outList() { return kDetectMode == kDetectBase ? 0u : 1u - tile.listIn; }

// Lists a pixel, whose samples are `p`, for refinement level `level` (once). The callers hold its
// whole record: lavapipe loads a storage buffer lane by lane, and one load of it costs fewer
// instructions than loading its fields where each is used (docs/performance.md, "Session 16").
void list(uvec2 pixel, uint level, PixelSamples p) {
    uint index = pixel.y * frame.width + pixel.x;
    // (After the base pass no pixel has denseSpp samples: denseSpp > base_spp.)
    if (kDetectMode != kDetectBase && (p.flags & kPixelDense) != 0u && p.count >= tile.denseSpp) return;
    const uint before = atomicMax(pixelLevels[index], level);
    if (before >= level) return;  // already listed this deep
    if (kDetectMode != kDetectBase) {
        // Every lister computes the same cap from the same samples; the first to list it writes it.
        const uint cap = frame.aaStepDivisor != 0u && before > 0u && samplesAgree(p) ? 2u * p.count : 0u;
        pixelSamples[index].flags = (p.flags & kPixelFlagBits) | (cap << kPixelStepShift);
    }
    uint out_ = outList();
    uint slot = atomicAdd(adaptive.listCount[out_], 1u);
    workLists[workListSlot(out_, slot)] = (pixel.y << 16u) | pixel.x;
}

bool inside(ivec2 q, ivec2 low, ivec2 high) { return all(greaterThanEqual(q, low)) && all(lessThan(q, high)); }

// kDetectBase's block and its one-pixel halo, each pixel's sRGB mean (xyz, as bits) and its first
// sample's hash (w), computed once for the block's invocations. lavapipe loads a storage buffer
// lane by lane, and each of the 8 neighbours a pixel compares took three such loads (sum, count,
// hash) and three pow; shared memory has no bounds checks, and this is one load.
const uint kHaloSide = uint(kDenseBlock) + 2u;
shared uvec4 haloKeys[kHaloSide * kHaloSide];

uvec4 detectionKey(PixelSamples p) { return uvec4(floatBitsToUint(srgbMean(p)), p.hash); }

bool disagree(uvec4 a, uvec4 b) {
    return a.w != b.w || any(greaterThan(abs(uintBitsToFloat(a.xyz) - uintBitsToFloat(b.xyz)), vec3(frame.aaThreshold)));
}

// kDetectBase: this invocation's pixel of its block (the blocks covering the region), listed by
// the rules or because its block is dense. No early return: the block's count needs a barrier.
void detectBase() {
    const ivec2 low = ivec2(tile.origin), high = ivec2(tile.origin + tile.extent);
    // The workgroup is one block (kWorkgroupSize == kDenseBlock, checked on the host).
    const ivec2 blockOrigin = ivec2((tile.origin / uint(kDenseBlock) + gl_WorkGroupID.xy) * uint(kDenseBlock));
    const ivec2 local = ivec2(gl_LocalInvocationID.xy);
    const ivec2 pixel = blockOrigin + local;
    const bool mine = inside(pixel, low, high);
    // The halo's keys; those outside the region are never read.
    for (uint e = gl_LocalInvocationIndex; e < kHaloSide * kHaloSide; e += uint(kDenseBlock * kDenseBlock)) {
        const ivec2 q = blockOrigin + ivec2(int(e % kHaloSide), int(e / kHaloSide)) - ivec2(1);
        if (inside(q, low, high)) haloKeys[e] = detectionKey(pixelSamples[q.y * frame.width + q.x]);
    }
    if (gl_LocalInvocationIndex == 0u) blockListed = 0u;
    memoryBarrierShared();
    barrier();
    bool refine = false, thin = false;
    PixelSamples self;
    const uint index = uint(pixel.y) * frame.width + uint(pixel.x);
    if (mine) {
        self = pixelSamples[index];
        // A pixel that may show a thin feature (the host's kLevelThinFeature) is listed, and
        // keeps kPixelThinFeature; its level is cleared for list()'s atomicMax.
        if (frame.aaThinFeatures != 0u && pixelLevels[index] == kLevelThinFeature) {
            thin = true;
            pixelLevels[index] = 0u;
        }
        refine = thin || uncertain(self) || (self.flags & kPixelHashMismatch) != 0u;
        const uvec4 selfKey = haloKeys[uint(local.y + 1) * kHaloSide + uint(local.x + 1)];
        for (int dy = -1; dy <= 1 && !refine; ++dy) {
            for (int dx = -1; dx <= 1 && !refine; ++dx) {
                ivec2 q = pixel + ivec2(dx, dy);
                if ((dx == 0 && dy == 0) || !inside(q, low, high)) continue;
                refine = disagree(selfKey, haloKeys[uint(local.y + 1 + dy) * kHaloSide + uint(local.x + 1 + dx)]);
            }
        }
    }
    if (refine) atomicAdd(blockListed, 1u);
    memoryBarrierShared();
    barrier();
    const bool dense = tile.denseSpp != 0u && blockListed >= uint(kDenseBlockListed);
    if (dense && gl_LocalInvocationIndex == 0u) atomicAdd(adaptive.denseBlocks, 1u);  // the statistics
    if (!mine) return;
    if (dense || thin) pixelSamples[index].flags |= (dense ? kPixelDense : 0u) | (thin ? kPixelThinFeature : 0u);
    if (refine || dense) list(uvec2(pixel), 1u, self);
}

void main() {
    loadFrame();
    if (kDetectMode == kDetectBase) {
        detectBase();
        return;
    }
    const ivec2 size = ivec2(frame.width, frame.height);
    const ivec2 low = ivec2(tile.origin), high = ivec2(tile.origin + tile.extent);
    uint item = listGroup() * kListGroupSize + gl_LocalInvocationIndex;
    if (item >= adaptive.listCount[tile.listIn]) return;
    uint packed = workLists[workListSlot(tile.listIn, item)];
    uvec2 pixel = uvec2(packed & 0xFFFFu, packed >> 16u);
    PixelSamples self = pixelSamples[pixel.y * frame.width + pixel.x];
    const uint next = tile.level + 1u;

    // On while uncertain (a thin feature's pixel: also while below kThinFeatureSpp), to the next
    // level's target (a dense pixel: to tile.denseSpp at most).
    const bool dense = (self.flags & kPixelDense) != 0u;
    const bool thin = (self.flags & kPixelThinFeature) != 0u && self.count < uint(kThinFeatureSpp);
    const uint nextTarget = dense ? min(tile.nextTarget, tile.denseSpp) : tile.nextTarget;
    if ((thin || uncertain(self)) && self.count < nextTarget) list(pixel, next, self);
    // An unrefined neighbour is listed on any disagreement; one refined at an earlier level only
    // when this pixel holds a discontinuity itself (its samples' hashes differ): a feature the
    // neighbour's samples may all have missed, not a smooth gradient steeper than the threshold.
    const bool feature = (self.flags & kPixelHashMismatch) != 0u;
    const uvec4 selfKey = detectionKey(self);
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = ivec2(pixel) + ivec2(dx, dy);
            if ((dx == 0 && dy == 0) || !inside(q, low, high)) continue;
            uint index = q.y * size.x + q.x;
            uint level = pixelLevels[index];
            if (level == 0u || (feature && level < tile.level)) {
                const PixelSamples other = pixelSamples[index];
                if (disagree(selfKey, detectionKey(other))) list(uvec2(q), next, other);
            }
        }
    }
}
