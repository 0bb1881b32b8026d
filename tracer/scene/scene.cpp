#include "tracer/scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace aperture {

glm::mat4 ObjectToWorld(const ObjectFrame& f) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), f.translate);
    m = glm::rotate(m, glm::radians(f.rotateDeg.x), glm::vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(f.rotateDeg.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(f.rotateDeg.z), glm::vec3(0, 0, 1));
    return glm::scale(m, f.scale);
}

}  // namespace aperture
