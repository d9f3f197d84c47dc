// ray_hit.glsl — ray/sphere and ray/plane intersection, closest hit and shadow transmittance.
// Float32. Spheres are found through the BVH (leaf order = sphere buffer order); planes, being
// unbounded, are tested one by one.
#ifndef ECLAIR_RAY_HIT_GLSL
#define ECLAIR_RAY_HIT_GLSL

#include "scene_buffers.glsl"

const float kInfinity = 3.402823466e38f;

struct HitRecord {
    float t;           // distance along the unit direction
    vec3 normal;       // geometric normal, unit, pointing to the outside of the surface
    uint material;     // index into materials[]
};

// Both roots of |o + t d - c| = r for a unit direction d, in ascending order; false on a miss.
// The discriminant is taken as r^2 - |f - (f.d) d|^2 (Hearn and Baker) so a small sphere far away
// keeps its precision, and the near root comes from c / q (Press et al.) to avoid cancellation.
bool sphereRoots(Sphere s, vec3 o, vec3 d, out float t0, out float t1) {
    vec3 f = o - s.center;
    float b = dot(f, d);
    vec3 closest = f - b * d;
    float r2 = s.radius * s.radius;
    float discriminant = r2 - dot(closest, closest);
    if (discriminant < 0.0f) return false;
    float c = dot(f, f) - r2;
    float q = -b - (b >= 0.0f ? 1.0f : -1.0f) * sqrt(discriminant);
    if (q == 0.0f) return false;
    float ta = c / q;
    float tb = q;
    t0 = min(ta, tb);
    t1 = max(ta, tb);
    return true;
}

// Distance to the plane along d, or -1 when the ray runs parallel to it.
float planeDistance(Plane p, vec3 o, vec3 d) {
    float denominator = dot(p.normal, d);
    if (denominator == 0.0f) return -1.0f;
    return dot(p.point - o, p.normal) / denominator;
}

// ---- BVH over the spheres ----------------------------------------------------------------------

// 1 / d with every component at least 2^-80 in magnitude (sign kept), so the slab test never
// computes 0 * infinity (Aila and Laine).
vec3 safeInverse(vec3 d) {
    const float tiny = 8.271806e-25f;  // 2^-80
    return 1.0f / vec3(abs(d.x) > tiny ? d.x : (d.x < 0.0f ? -tiny : tiny),
                       abs(d.y) > tiny ? d.y : (d.y < 0.0f ? -tiny : tiny),
                       abs(d.z) > tiny ? d.z : (d.z < 0.0f ? -tiny : tiny));
}

// Entry distance into [lo, hi] within [0, tMax], or kInfinity on a miss. `<=` keeps flat boxes.
float slabEntry(vec3 lo, vec3 hi, vec3 o, vec3 invD, float tMax) {
    vec3 t0 = (lo - o) * invD;
    vec3 t1 = (hi - o) * invD;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, 0.0f));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax));
    return enter <= leave ? enter : kInfinity;
}

float childEntry(uint ref, vec3 lo, vec3 hi, vec3 o, vec3 invD, float tMax) {
    return ref == kBvhEmptyChild ? kInfinity : slabEntry(lo, hi, o, invD, tMax);
}

bool isLeaf(uint ref) { return (ref & kBvhLeafBit) != 0u; }
uint leafFirst(uint ref) { return ref & 0x07FFFFFFu; }
uint leafCount(uint ref) { return ((ref >> 27) & 0xFu) + 1u; }

void hitSphereLeaf(uint ref, vec3 o, vec3 d, inout HitRecord hit) {
    uint end = leafFirst(ref) + leafCount(ref);
    for (uint i = leafFirst(ref); i < end; ++i) {
        float t0, t1;
        if (!sphereRoots(spheres[i], o, d, t0, t1)) continue;
        float t = t0 > 0.0f ? t0 : t1;
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.normal = (o + t * d - spheres[i].center) / spheres[i].radius;
            hit.material = spheres[i].material;
        }
    }
}

// Closest sphere hit: leaves are tested as soon as their box is entered; of two interior
// children the nearer is visited first and the farther is pushed.
void closestSphereHit(vec3 o, vec3 d, inout HitRecord hit) {
    if (frame.bvhNodeCount == 0u) return;
    vec3 invD = safeInverse(d);
    uint stack[kBvhStackSize];
    uint stackSize = 0u;
    uint node = 0u;
    while (true) {
        BvhNode n = bvhNodes[node];
        float tLeft = childEntry(n.leftRef, n.leftMin, n.leftMax, o, invD, hit.t);
        float tRight = childEntry(n.rightRef, n.rightMin, n.rightMax, o, invD, hit.t);
        if (tLeft < kInfinity && isLeaf(n.leftRef)) {
            hitSphereLeaf(n.leftRef, o, d, hit);
            tLeft = kInfinity;
        }
        if (tRight < kInfinity && isLeaf(n.rightRef)) {
            hitSphereLeaf(n.rightRef, o, d, hit);
            tRight = kInfinity;
        }
        bool left = tLeft < kInfinity, right = tRight < kInfinity;
        if (left && right) {
            bool leftFirst = tLeft <= tRight;
            stack[stackSize++] = leftFirst ? n.rightRef : n.leftRef;
            node = leftFirst ? n.leftRef : n.rightRef;
        } else if (left || right) {
            node = left ? n.leftRef : n.rightRef;
        } else {
            if (stackSize == 0u) break;
            node = stack[--stackSize];
        }
    }
}

// Closest hit with t > 0.
bool closestHit(vec3 o, vec3 d, out HitRecord hit) {
    hit.t = kInfinity;
    hit.normal = vec3(0.0f);
    hit.material = 0u;
    closestSphereHit(o, d, hit);
    for (uint i = 0u; i < frame.planeCount; ++i) {
        float t = planeDistance(planes[i], o, d);
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.normal = planes[i].normal;
            hit.material = planes[i].material;
        }
    }
    if (hit.t == kInfinity) return false;
    hit.normal = normalize(hit.normal);
    return true;
}

// Filter colour of one crossing of a surface: kt * Sd, or black for an opaque occluder.
vec3 crossingFilter(uint material) {
    Material m = materials[material];
    return kTransparentShadows ? m.kt * m.diffuse : vec3(0.0f);
}

// Multiplies `transmittance` by the filter of every sphere surface crossed in (0, tMax) in one
// leaf.
void filterSphereLeaf(uint ref, vec3 o, vec3 d, float tMax, inout vec3 transmittance) {
    uint end = leafFirst(ref) + leafCount(ref);
    for (uint i = leafFirst(ref); i < end; ++i) {
        float t0, t1;
        if (!sphereRoots(spheres[i], o, d, t0, t1)) continue;
        uint crossings = uint(t0 > 0.0f && t0 < tMax) + uint(t1 > 0.0f && t1 < tMax);
        for (uint k = 0u; k < crossings; ++k) transmittance *= crossingFilter(spheres[i].material);
    }
}

// Fraction of light (per channel) that reaches o + tMax d from o: every surface crossing in
// (0, tMax) multiplies by its filter; once nothing gets through the search ends (any hit).
vec3 shadowTransmittance(vec3 o, vec3 d, float tMax) {
    vec3 transmittance = vec3(1.0f);
    for (uint i = 0u; i < frame.planeCount; ++i) {
        float t = planeDistance(planes[i], o, d);
        if (t > 0.0f && t < tMax) {
            transmittance *= crossingFilter(planes[i].material);
            if (transmittance == vec3(0.0f)) return transmittance;
        }
    }
    if (frame.bvhNodeCount == 0u) return transmittance;
    vec3 invD = safeInverse(d);
    uint stack[kBvhStackSize];
    uint stackSize = 1u;
    stack[0] = 0u;
    while (stackSize > 0u) {
        BvhNode n = bvhNodes[stack[--stackSize]];
        if (childEntry(n.leftRef, n.leftMin, n.leftMax, o, invD, tMax) < kInfinity) {
            if (isLeaf(n.leftRef)) filterSphereLeaf(n.leftRef, o, d, tMax, transmittance);
            else stack[stackSize++] = n.leftRef;
        }
        if (childEntry(n.rightRef, n.rightMin, n.rightMax, o, invD, tMax) < kInfinity) {
            if (isLeaf(n.rightRef)) filterSphereLeaf(n.rightRef, o, d, tMax, transmittance);
            else stack[stackSize++] = n.rightRef;
        }
        if (transmittance == vec3(0.0f)) return transmittance;
    }
    return transmittance;
}

#endif
