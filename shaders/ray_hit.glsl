// ray_hit.glsl — ray/sphere and ray/plane intersection, closest hit and shadow transmittance.
// Float32, brute force over the primitives.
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

// Closest hit with t in (0, tMax).
bool closestHit(vec3 o, vec3 d, out HitRecord hit) {
    hit.t = kInfinity;
    hit.normal = vec3(0.0f);
    hit.material = 0u;
    for (uint i = 0u; i < frame.sphereCount; ++i) {
        float t0, t1;
        if (!sphereRoots(spheres[i], o, d, t0, t1)) continue;
        float t = t0 > 0.0f ? t0 : t1;
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.normal = (o + t * d - spheres[i].center) / spheres[i].radius;
            hit.material = spheres[i].material;
        }
    }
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

// Fraction of light (per channel) that reaches o + tMax d from o: every surface crossing in
// (0, tMax) multiplies by its filter; an opaque crossing ends the search.
vec3 shadowTransmittance(vec3 o, vec3 d, float tMax) {
    vec3 transmittance = vec3(1.0f);
    for (uint i = 0u; i < frame.sphereCount; ++i) {
        float t0, t1;
        if (!sphereRoots(spheres[i], o, d, t0, t1)) continue;
        uint crossings = uint(t0 > 0.0f && t0 < tMax) + uint(t1 > 0.0f && t1 < tMax);
        for (uint k = 0u; k < crossings; ++k) transmittance *= crossingFilter(spheres[i].material);
        if (transmittance == vec3(0.0f)) return transmittance;
    }
    for (uint i = 0u; i < frame.planeCount; ++i) {
        float t = planeDistance(planes[i], o, d);
        if (t > 0.0f && t < tMax) {
            transmittance *= crossingFilter(planes[i].material);
            if (transmittance == vec3(0.0f)) return transmittance;
        }
    }
    return transmittance;
}

#endif
