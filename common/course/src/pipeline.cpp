#include "motor/pipeline.hpp"

namespace motor {

std::vector<glm::vec4> transform_positions(const Mesh& mesh, const glm::mat4& model_to_clip) {
    std::vector<glm::vec4> clip;
    clip.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) clip.push_back(model_to_clip * glm::vec4(p, 1.0f));
    return clip;
}

}  // namespace motor
