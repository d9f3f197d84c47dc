// spawn_offset.glsl — where spawned rays start and where shadow rays stop (pbrt's error bounds):
// each hit carries a conservative per-axis bound on its point's absolute error (surfaceAt,
// ray_hit.glsl); a spawned ray starts that far off the surface along the geometric normal,
// dot(|Ng|, error), the result rounded one float further from the surface per component.
#ifndef ECLAIR_SPAWN_OFFSET_GLSL
#define ECLAIR_SPAWN_OFFSET_GLSL

#include "naive_techniques.glsl"

// gamma(n) = n u / (1 - n u), u = 2^-24: the relative error bound of n correctly rounded float
// operations (kFloatUnitRoundoff, gpu_types.h). Vulkan allows division 2.5 ulp and sqrt about
// 3, so the bounds below count such an operation as several.
float gammaBound(float n) { return n * kFloatUnitRoundoff / (1.0f - n * kFloatUnitRoundoff); }

// The next float above / below v (v finite or infinite, not NaN).
float nextFloatUp(float v) {
    if (v == 0.0f) return intBitsToFloat(1);  // +-0: the smallest positive float
    if (isinf(v) && v > 0.0f) return v;
    return intBitsToFloat(floatBitsToInt(v) + (v > 0.0f ? 1 : -1));
}
float nextFloatDown(float v) {
    if (v == 0.0f) return -intBitsToFloat(1);
    if (isinf(v) && v < 0.0f) return v;
    return intBitsToFloat(floatBitsToInt(v) + (v > 0.0f ? -1 : 1));
}

// Wachter and Binder's integer-ulp offset (Ray Tracing Gems, ch. 6): 256 n_i ulps per component,
// a fixed 2^-16 n_i near 0. Used only where no error bound can be derived: when the bound came
// out infinite or NaN (an intermediate overflowed).
vec3 wachterBinderPoint(vec3 p, vec3 n) {
    const float origin = 1.0f / 32.0f, floatScale = 1.0f / 65536.0f, intScale = 256.0f;
    ivec3 steps = ivec3(intScale * n);
    vec3 moved = vec3(intBitsToFloat(floatBitsToInt(p.x) + (p.x < 0.0f ? -steps.x : steps.x)),
                      intBitsToFloat(floatBitsToInt(p.y) + (p.y < 0.0f ? -steps.y : steps.y)),
                      intBitsToFloat(floatBitsToInt(p.z) + (p.z < 0.0f ? -steps.z : steps.z)));
    return vec3(abs(p.x) < origin ? p.x + floatScale * n.x : moved.x,
                abs(p.y) < origin ? p.y + floatScale * n.y : moved.y,
                abs(p.z) < origin ? p.z + floatScale * n.z : moved.z);
}

// p + offset with each component moved one float further in the offset's direction.
float roundedAway(float sum, float offset) {
    return offset > 0.0f ? nextFloatUp(sum) : (offset < 0.0f ? nextFloatDown(sum) : sum);
}

// The origin of a ray spawned from hit point P (per-axis error bound `error`) on side `side`
// (+1: the side the geometric normal Ng points to, -1: the other). kNaiveScaledOffset is the
// former rule, P + side Ng 1e-4 (1 + max|P_i|); kNaiveOffset a fixed 1e-4.
vec3 spawnPoint(vec3 P, vec3 error, vec3 Ng, float side) {
    vec3 n = side * Ng;
    if (naive(kNaiveOffset)) return P + n * kRayEpsilon;
    if (naive(kNaiveScaledOffset)) {
        vec3 a = abs(P);
        return P + n * (kRayEpsilon * (1.0f + max(a.x, max(a.y, a.z))));
    }
    float distance = dot(abs(Ng), error);
    if (!(distance <= 3.402823466e38f)) return wachterBinderPoint(P, n);  // Inf or NaN bound
    vec3 offset = distance * n;
    vec3 o = P + offset;
    return vec3(roundedAway(o.x, offset.x), roundedAway(o.y, offset.y), roundedAway(o.z, offset.z));
}

// How far a shadow ray from `origin` to a light at `light` is traced: the distance less a bound
// on its rounding and on an occluder's distance there, so a surface the light sits on does not
// shadow it.
float shadowRayLength(vec3 origin, vec3 light) {
    float len = length(light - origin);
    if (naive(kNaiveOffset | kNaiveScaledOffset)) return len;
    vec3 a = abs(light);
    return len - gammaBound(16.0f) * (len + max(a.x, max(a.y, a.z)));
}

#endif
