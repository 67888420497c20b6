#include "core/scene/scene.h"

#include <cmath>

namespace accelscope {

bool Scene::add_triangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                         uint32_t mesh, uint32_t instance, uint32_t face) {
    auto finite3 = [](const glm::vec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    const bool finite = finite3(v0) && finite3(v1) && finite3(v2);
    if (!finite) {
        ++stats.dropped_nonfinite;
        return false;
    }
    const Triangle tri{v0, v1, v2};
    // Exactly zero area: a ray can never hit it (the watertight test returns det == 0).
    if (glm::cross(v1 - v0, v2 - v0) == glm::vec3(0.0f)) {
        ++stats.dropped_degenerate;
        return false;
    }
    triangles.push_back(tri);
    mesh_id.push_back(mesh);
    instance_id.push_back(instance);
    face_id.push_back(face);
    bounds.grow(tri.bounds());
    if (instance < instances.size()) ++instances[instance].triangle_count;
    return true;
}

uint32_t Scene::begin_instance(uint32_t mesh, std::string name, const glm::mat4& transform) {
    InstanceInfo info;
    info.name = std::move(name);
    info.mesh = mesh;
    info.transform = transform;
    info.first_triangle = static_cast<uint32_t>(triangles.size());
    instances.push_back(std::move(info));
    return static_cast<uint32_t>(instances.size() - 1);
}

uint32_t Scene::add_mesh(std::string name, uint32_t source_faces) {
    meshes.push_back({std::move(name), source_faces});
    return static_cast<uint32_t>(meshes.size() - 1);
}

void Scene::recompute_bounds() {
    bounds = Aabb{};
    for (const Triangle& t : triangles) bounds.grow(t.bounds());
}

}  // namespace accelscope
