#include "scene/shown_mesh.hpp"

#include <utility>

namespace igstudio {

namespace {

const glm::vec3 kObjectColour(0.55F, 0.62F, 0.78F);

}  // namespace

ShownMesh::ShownMesh(std::string name, std::shared_ptr<const Mesh> mesh) : name_(std::move(name)) {
    setMeshes(std::move(mesh));
}

void ShownMesh::setMeshes(std::shared_ptr<const Mesh> mesh, std::shared_ptr<const Mesh> textured) {
    textured_ = textured ? std::move(textured) : mesh;
    mesh_ = std::move(mesh);
}

std::vector<DrawItem> ShownMesh::items(const Showing& showing) const {
    DrawItem item;
    item.model = showing.turn;
    item.mesh = isTextured(showing.style) ? textured_ : mesh_;
    item.colour = kObjectColour;
    return {item};
}

}  // namespace igstudio
