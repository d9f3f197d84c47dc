// primitive_tests.glsl — ray/primitive intersection in float32: spheres, watertight triangles,
// open cones and cylinders, planes. Each test takes a unit direction and reports distances t > 0.
#ifndef ECLAIR_PRIMITIVE_TESTS_GLSL
#define ECLAIR_PRIMITIVE_TESTS_GLSL

#include "naive_techniques.glsl"
#include "scene_buffers.glsl"
#include "select_min_max.glsl"
#include "spawn_offset.glsl"

const float kInfinity = 3.402823466e38f;

// ---- Spheres -----------------------------------------------------------------------------------

// Both roots of |o + t d - c| = r for a unit direction d, in ascending order; false on a miss.
// The discriminant is taken as r^2 - |f - (f.d) d|^2 (Hearn and Baker) so a small sphere far away
// keeps its precision, and the near root comes from c / q (Press et al.) to avoid cancellation.
bool sphereRoots(vec3 centre, float radius, vec3 o, vec3 d, out float t0, out float t1) {
    if (naive(kNaiveSphere)) return textbookSphereRoots(centre, radius, o, d, t0, t1);
    vec3 f = o - centre;
    float b = dot(f, d);
    vec3 closest = f - b * d;
    float r2 = radius * radius;
    float discriminant = r2 - dot(closest, closest);
    if (discriminant < 0.0f) return false;
    float c = dot(f, f) - r2;
    float q = -b - (b >= 0.0f ? 1.0f : -1.0f) * sqrt(discriminant);
    if (q == 0.0f) return false;
    float ta = c / q;
    float tb = q;
    t0 = lesser(ta, tb);  // c / q and q: never NaN (q != 0)
    t1 = greater(ta, tb);
    return true;
}

// Per-axis bound on how far P is from the sphere: the residual |P - c| - r as computed, plus the
// rounding of computing it: P - c (u), its squared length (gamma(3)), and Vulkan's sqrt (about
// 3 ulps, 6 u) of |P - c|.
vec3 sphereHitError(vec3 centre, float radius, vec3 P) {
    float distance = length(P - centre);
    return vec3(abs(distance - radius) + gammaBound(10.0f) * distance);
}

// ---- Triangles: Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection" (JCGT 2013) ----

// Per-ray set-up: the axis permutation that makes z the dominant direction axis (x and y swapped
// when d_z < 0, to keep the winding) and the shear that maps the ray onto +z, folded into three
// row vectors so that a vertex v - o maps to (dot(v - o, rowX), dot(.., rowY), dot(.., rowZ))
// without dynamic component indexing. Rows hold only 1, -shear and 0 entries, so each mapped
// coordinate is the WBW expression itself (a_kx - S_x a_kz, ...), the same for every triangle that
// shares the vertex.
struct TriangleRay {
    vec3 direction;  // for the naive Moller-Trumbore test only
    vec3 rowX;  // e_kx - (d_kx / d_kz) e_kz
    vec3 rowY;  // e_ky - (d_ky / d_kz) e_kz
    vec3 rowZ;  // e_kz / d_kz
};

TriangleRay triangleRay(vec3 d) {
    vec3 a = abs(d);
    uint kz = a.x > a.y ? (a.x > a.z ? 0u : 2u) : (a.y > a.z ? 1u : 2u);
    uint kx = kz == 2u ? 0u : kz + 1u;
    uint ky = kx == 2u ? 0u : kx + 1u;
    if (d[kz] < 0.0f) {
        uint swap = kx;
        kx = ky;
        ky = swap;
    }
    vec3 ez = vec3(0.0f), ex = vec3(0.0f), ey = vec3(0.0f);
    ez[kz] = 1.0f;
    ex[kx] = 1.0f;
    ey[ky] = 1.0f;
    TriangleRay r;
    r.direction = d;
    r.rowX = ex - (d[kx] / d[kz]) * ez;
    r.rowY = ey - (d[ky] / d[kz]) * ez;
    r.rowZ = ez / d[kz];
    return r;
}

// Two-sided hit in (0, tMax); weights = barycentric weights of p0, p1, p2. The edge functions
// are `precise` (no fused multiply-add) so two triangles sharing an edge compute exactly
// opposite values for it: a ray cannot slip between them.
bool triangleHit(vec3 p0, vec3 p1, vec3 p2, vec3 o, TriangleRay r, float tMax, out float t,
                 out vec3 weights) {
    if (naive(kNaiveTriangle)) return mollerTrumboreHit(p0, p1, p2, o, r.direction, tMax, t, weights);
    vec3 A = p0 - o, B = p1 - o, C = p2 - o;
    float ax = dot(A, r.rowX), ay = dot(A, r.rowY);
    float bx = dot(B, r.rowX), by = dot(B, r.rowY);
    float cx = dot(C, r.rowX), cy = dot(C, r.rowY);
    precise float u = cx * by - cy * bx;
    precise float v = ax * cy - ay * cx;
    precise float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    float det = u + v + w;
    if (det == 0.0f) return false;
    float T = u * dot(A, r.rowZ) + v * dot(B, r.rowZ) + w * dot(C, r.rowZ);
    t = T / det;
    if (!(t > 0.0f && t < tMax)) return false;  // also rejects NaN
    weights = vec3(u, v, w) / det;
    return true;
}

// The hit point at barycentric weights w (u, v, w over their computed sum) with a bound on its
// error along the triangle's unit normal n. Weights that sum to exactly 1 give a point of the
// triangle's plane whatever their own error, so the point leaves the plane only by the rounding
// of the interpolation, gamma(3) sum |w_i p_i| per axis, and by the weights' sum missing 1 (the
// sum, u each, and Vulkan's 2.5-ulp division: gamma(7)) times the plane's distance from the
// origin |n . p0|, which the second term carries along n: dot(|n|, error) bounds the whole.
vec3 triangleHitPoint(vec3 p0, vec3 p1, vec3 p2, vec3 w, vec3 n, out vec3 error) {
    vec3 a = w.x * p0, b = w.y * p1, c = w.z * p2;
    error = gammaBound(3.0f) * (abs(a) + abs(b) + abs(c)) + (gammaBound(8.0f) * abs(dot(n, p0))) * abs(n);
    return a + b + c;
}

// ---- Open cones and cylinders --------------------------------------------------------------

// Radius r(h) = rb + k h along the unit axis from the base (k = (ra - rb) / length). Points of the
// infinite surface solve |radial(o + t d)|^2 = r(h(t))^2, a quadratic in t; only roots with
// start <= h <= end belong to the open cone (0 and length unless it is a piece). The quadratic is solved about the ray's point nearest
// the axis (clamped to the slab 0 <= h <= length), so its terms are of the size of r^2 and not of
// |o - base|^2, which cancels to nothing for a thin cone far away (kNaiveCone: the former
// quadratic, solved about the ray's own origin). Returns the roots in ascending order with their
// validity.
bool coneRoots(Primitive p, vec3 o, vec3 d, out float t0, out float t1, out bvec2 valid) {
    vec3 axis = p.b.xyz;
    float len = p.b.w, rb = p.c.x;
    float k = (p.c.y - rb) / len;
    vec3 f = o - p.a;
    float fA = dot(f, axis), dA = dot(d, axis);
    vec3 fR = f - fA * axis, dR = d - dA * axis;
    float dR2 = dot(dR, dR);
    float tc = dR2 > 0.0f ? -dot(fR, dR) / dR2 : 0.0f;  // closest approach to the axis
    if (naive(kNaiveCone)) {
        tc = 0.0f;
    } else if (dA != 0.0f) {
        float tBase = -fA / dA, tEnd = (len - fA) / dA;
        tc = lesser(greater(tc, lesser(tBase, tEnd)), greater(tBase, tEnd));  // clamp; none is NaN (dA != 0)
    }
    vec3 g = f + tc * d;  // the new origin, relative to the base, in the cone's slab
    float gA = dot(g, axis);
    vec3 gR = g - gA * axis;
    float r0 = rb + k * gA;
    float a = dR2 - k * k * dA * dA;
    float halfB = dot(gR, dR) - k * dA * r0;
    float c = dot(gR, gR) - r0 * r0;
    float discriminant = halfB * halfB - a * c;
    if (!(discriminant >= 0.0f)) return false;  // also rejects NaN
    float q = -halfB - (halfB >= 0.0f ? 1.0f : -1.0f) * sqrt(discriminant);
    if (q == 0.0f) return false;
    float sa = c / q;
    float sb = a != 0.0f ? q / a : sa;  // a = 0: the ray is parallel to a generator, one root
    float s0 = lesser(sa, sb), s1 = greater(sa, sb);  // never NaN (q != 0, a != 0)
    t0 = tc + s0;
    t1 = tc + s1;
    float h0 = gA + s0 * dA, h1 = gA + s1 * dA;
    valid = bvec2(h0 >= p.c.z && h0 <= p.c.w, h1 >= p.c.z && h1 <= p.c.w);  // the piece's axial range
    return true;
}

// One Newton step along d towards the cone surface from a point P near it: -F / F' with
// F(t) = |radial(P + t d)|^2 - r(h)^2; 0 where the ray grazes the surface.
float coneNewtonStep(Primitive p, vec3 P, vec3 d) {
    vec3 axis = p.b.xyz;
    float rb = p.c.x;
    float k = (p.c.y - rb) / p.b.w;
    vec3 f = P - p.a;
    float fA = dot(f, axis), dA = dot(d, axis);
    vec3 fR = f - fA * axis, dR = d - dA * axis;
    float r = rb + k * fA;
    float halfSlope = dot(fR, dR) - k * dA * r;
    return halfSlope != 0.0f ? -(dot(fR, fR) - r * r) / (2.0f * halfSlope) : 0.0f;
}

// Per-axis bound on how far P is from the cone's surface: the residual |radial| - r(h) as
// computed, plus the rounding of computing it (of the size of |P - base|, the radius and the
// radial distance: the frame's dot products, k's division, Vulkan's sqrt).
vec3 coneHitError(Primitive p, vec3 P) {
    vec3 axis = p.b.xyz;
    float k = (p.c.y - p.c.x) / p.b.w;
    vec3 f = P - p.a;
    float fA = dot(f, axis);
    float radial = length(f - fA * axis), radius = p.c.x + k * fA;
    return vec3(abs(radial - radius) + gammaBound(10.0f) * (length(f) + abs(radius) + radial));
}

// Outward unit normal of the cone surface at P: the gradient of |radial| - r(h).
vec3 coneNormal(Primitive p, vec3 P) {
    vec3 axis = p.b.xyz;
    float k = (p.c.y - p.c.x) / p.b.w;
    vec3 f = P - p.a;
    vec3 radial = f - dot(f, axis) * axis;
    if (dot(radial, radial) == 0.0f) return k < 0.0f ? axis : -axis;  // the tip of a pointed cone
    return normalize(normalize(radial) - k * axis);
}

// ---- Planes ------------------------------------------------------------------------------------

// A hit point P of the plane moved onto it: P - r n with r = dot(P - point, n), and a bound on
// its distance from the plane, along n. r is off by gamma(4) of |P - point| along n (each
// difference rounds relative to itself) and by u of r for |n| = 1 +- u; P - r n by u of |P'|. A
// ray spawned from there must see the plane behind it: its own numerator dot(point - o, n) is
// off by gamma(4) of |point - o| along n. For an axis-aligned plane every step but the last is
// exact. Only the distance from the plane matters for spawning along n, so the bound is returned
// along n: |n| e, whose dot(|n|, .) is e.
vec3 planeHitPoint(Plane p, vec3 P, out vec3 error) {
    vec3 n = p.normal, away = P - p.point;
    vec3 onPlane = P - dot(away, n) * n;
    vec3 an = abs(n);
    float e = gammaBound(9.0f) * dot(an, abs(away)) + gammaBound(1.0f) * dot(an, abs(onPlane));
    error = e * an;
    return onPlane;
}

// Distance to the plane along d, or -1 when the ray runs parallel to it.
float planeDistance(Plane p, vec3 o, vec3 d) {
    float denominator = dot(p.normal, d);
    if (denominator == 0.0f) return -1.0f;
    return dot(p.point - o, p.normal) / denominator;
}

#endif
