// naive_techniques.glsl — the cheaper, naive alternatives of the robust techniques (kSpecNaive,
// the kNaive* bits of gpu_types.h), for `eclair-lab stability` to measure what robustness costs
// and buys. kNaive is 0 everywhere else, so every naive(...) folds to false and these compile out.
#ifndef ECLAIR_NAIVE_TECHNIQUES_GLSL
#define ECLAIR_NAIVE_TECHNIQUES_GLSL

#include "scene_buffers.glsl"

bool naive(uint technique) { return (kNaive & technique) != 0u; }

// kNaiveSphere: both roots of the textbook quadratic (b^2 - ac with half b), in ascending order.
bool textbookSphereRoots(vec3 centre, float radius, vec3 o, vec3 d, out float t0, out float t1) {
    vec3 g = o - centre;
    float hb = dot(g, d), cc = dot(g, g) - radius * radius, disc = hb * hb - cc;
    if (disc < 0.0f) return false;
    t0 = -hb - sqrt(disc);
    t1 = -hb + sqrt(disc);
    return true;
}

// kNaiveTriangle: Moller-Trumbore, not watertight; a two-sided hit in (0, tMax).
bool mollerTrumboreHit(vec3 p0, vec3 p1, vec3 p2, vec3 o, vec3 d, float tMax, out float t,
                       out vec3 weights) {
    vec3 e1 = p1 - p0, e2 = p2 - p0;
    vec3 pv = cross(d, e2);
    float det = dot(e1, pv);
    if (det == 0.0f) return false;
    float inv = 1.0f / det;
    vec3 s = o - p0;
    float u = dot(s, pv) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    vec3 qv = cross(s, e1);
    float v = dot(d, qv) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    t = dot(e2, qv) * inv;
    if (!(t > 0.0f && t < tMax)) return false;
    weights = vec3(1.0f - u - v, u, v);
    return true;
}

#endif
