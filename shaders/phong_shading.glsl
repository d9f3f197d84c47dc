// phong_shading.glsl — the local illumination model: ambient, Lambert, Phong (or W(theta)),
// distance attenuation and hard shadows, summed over point lights and area-light samples.
#ifndef ECLAIR_PHONG_SHADING_GLSL
#define ECLAIR_PHONG_SHADING_GLSL

#include "ray_hit.glsl"
#include "spawn_offset.glsl"

// f(d) = min(1, 1 / (a0 + a1 d + a2 d^2)).
float distanceAttenuation(vec3 a, float d) {
    float denominator = a.x + d * (a.y + d * a.z);
    return denominator <= 1.0f ? 1.0f : 1.0f / denominator;
}

// The shadow rays of one sample's ray tree.
struct ShadowRays {
    uint traced;
    // The latest light sample in front of its point was shadowed. A light at the point itself
    // leaves it as it was, as in the CPU reference.
    bool blocked;
};

// Light arriving at P from one point light, times the Lambert and Phong terms.
// N faces the viewer (V), so a light behind the surface (N.L <= 0) contributes nothing.
// Shadow rays start at `shadowOrigin`, P moved off the surface along its geometric normal.
vec3 lightContribution(vec3 P, vec3 shadowOrigin, vec3 N, vec3 V, Material m, vec3 lightPos,
                       vec3 intensity, vec3 attenuation, inout ShadowRays shadows) {
    vec3 toLight = lightPos - P;
    float distance = length(toLight);
    if (!(distance > 0.0f)) return vec3(0.0f);
    vec3 L = toLight / distance;
    float NdotL = dot(N, L);
    shadows.blocked = false;
    if (NdotL <= 0.0f) {
        recordLightBehind(NdotL);
        return vec3(0.0f);
    }
    // The recorded sample's blocked light samples go on to record their terms (as the CPU tree's).
    bool recording = kRecordTree && gRecording;

    // Hard shadow: a shadow ray from just above P to the light.
    vec3 visibility = vec3(1.0f);
    if (kShadows) {
        ++shadows.traced;
        visibility = shadowTransmittance(shadowOrigin, L, shadowRayLength(shadowOrigin, lightPos));
        shadows.blocked = visibility == vec3(0.0f);
        if (visibility == vec3(0.0f) && !recording) return vec3(0.0f);
    }

    vec3 diffuse = m.kd * m.diffuse * NdotL;
    vec3 specular = vec3(0.0f);
    vec3 R = 2.0f * NdotL * N - L;
    float VdotR = dot(V, R);
    float W = m.ks;
    if (kFresnel && m.fresnel != 0u) {
        W = m.fresnelF0 + (1.0f - m.fresnelF0) * pow(1.0f - NdotL, 5.0f);
    }
    if (kSpecular && VdotR > 0.0f) {
        float highlight = m.shininess == 0.0f ? 1.0f : pow(min(VdotR, 1.0f), m.shininess);
        specular = W * m.specular * highlight;
    }
    float f = kLightAttenuation ? distanceAttenuation(attenuation, distance) : 1.0f;
    vec3 light = f * intensity * visibility;
    recordLightSample(NdotL, min(VdotR, 1.0f), f, visibility, W, light * diffuse, light * specular);
    if (visibility == vec3(0.0f)) return vec3(0.0f);
    return light * (diffuse + specular);
}

// ka Sd Ia + the sum over every light sample. N is the shading normal facing V. Bit i of
// `blockedLights` is set when the shadow ray to point light i was blocked (adaptive AA: hard
// shadow edges; area-light penumbrae vary smoothly and are left to the colour test).
vec3 localColour(vec3 P, vec3 shadowOrigin, vec3 N, vec3 V, Material m, inout ShadowRays shadows,
                 out uint blockedLights) {
    blockedLights = 0u;
    vec3 colour = m.ka * m.diffuse * frame.ambient.rgb;
    if (kPointLights) {
        for (uint i = 0u; i < frame.pointLightCount; ++i) {
            countLoopIteration();
            PointLight light = pointLightAt(i);
            recordLightBegin(i, false);
            selectOccluderSlot(i);
            colour += lightContribution(P, shadowOrigin, N, V, m, light.position, light.intensity,
                                        light.attenuation, shadows);
            recordLightEnd();
            blockedLights = (blockedLights << 1u) | uint(shadows.blocked);
        }
    }
    if (kAreaLights) {
        for (uint i = 0u; i < frame.areaLightCount; ++i) {
            countLoopIteration();
            AreaLight light = areaLights[i];
            recordLightBegin(i, true);
            selectOccluderSlot(frame.pointLightCount + i);
            for (uint v = 0u; v < light.samplesV; ++v) {
                countLoopIteration();
                for (uint u = 0u; u < light.samplesU; ++u) {
                    countLoopIteration();
                    vec3 position = light.corner
                                  + ((float(u) + 0.5f) / float(light.samplesU)) * light.edgeU
                                  + ((float(v) + 0.5f) / float(light.samplesV)) * light.edgeV;
                    colour += lightContribution(P, shadowOrigin, N, V, m, position, light.sampleIntensity,
                                                light.attenuation, shadows);
                }
            }
            recordLightEnd();
        }
    }
    return colour;
}

#endif
