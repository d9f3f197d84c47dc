// srgb.glsl — the IEC 61966-2-1 transfer of linear values in [0, 1], for adaptive antialiasing's
// tests, which compare colours as the display shows them (host: image_io linearToSrgb).
#ifndef ECLAIR_SRGB_GLSL
#define ECLAIR_SRGB_GLSL

vec3 srgbEncode(vec3 c) {
    return mix(12.92f * c, 1.055f * pow(c, vec3(1.0f / 2.4f)) - 0.055f, greaterThan(c, vec3(0.0031308f)));
}

#endif
