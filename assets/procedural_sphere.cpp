#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "assets/procedural.h"
#include "assets/procedural_shapes.h"

namespace accelscope {

Scene make_sphere(uint32_t n, glm::vec3 center, float radius) {
    // 12 k^2 triangles: the k closest to n (at least 1, a projected cube of 12 triangles).
    const uint32_t k = std::max(1u, uint32_t(std::lround(std::sqrt(double(n) / 12.0))));
    Scene s;
    s.name = "procedural:sphere:" + std::to_string(n);
    const glm::mat4 place = glm::scale(glm::translate(glm::mat4(1.0f), center), glm::vec3(radius));
    add_indexed_mesh(s, "sphere", cube_sphere(k), place);
    return s;
}

}  // namespace accelscope
