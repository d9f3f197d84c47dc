// cpu_ray.h — the CPU reference's ray, in double precision.
#pragma once

#include "scene/scene.h"

namespace eclair::cpu {

struct Ray {
    Vec3 origin;
    Vec3 direction;  // unit length
};

}  // namespace eclair::cpu
