// select_min_max.glsl — min and max as a compare and a select, for distances that are never NaN.
// lavapipe gives GLSL's min and max a NaN rule (a compare for unordered operands and a blend on
// top of vminps); this form is one vminps or vmaxps (x86's own rule: the second operand if either
// is NaN), the same value wherever neither operand is NaN. A node step's two slab tests take
// twenty: 5 % of the bunny's camera-ray kernel instructions.
#ifndef ECLAIR_SELECT_MIN_MAX_GLSL
#define ECLAIR_SELECT_MIN_MAX_GLSL

float lesser(float a, float b) { return a < b ? a : b; }
float greater(float a, float b) { return a > b ? a : b; }
vec3 lesser(vec3 a, vec3 b) { return mix(b, a, lessThan(a, b)); }
vec3 greater(vec3 a, vec3 b) { return mix(b, a, greaterThan(a, b)); }

#endif
