#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "scene/shown_object.hpp"

namespace igstudio {

// One mesh shown as it is: the built-in solids, the chess board and a loaded model (or a
// revolved profile). It is one node, framed by its vertices, in the viewer's object colour.
class ShownMesh final : public ShownObject {
  public:
    ShownMesh() = default;
    ShownMesh(std::string name, std::shared_ptr<const Mesh> mesh);

    // `textured`, if given, is drawn in the textured styles (a solid's or a revolved profile's
    // seam variant); the mesh itself otherwise.
    void setMeshes(std::shared_ptr<const Mesh> mesh,
                   std::shared_ptr<const Mesh> textured = nullptr);
    void setName(std::string name) { name_ = std::move(name); }
    // The mesh the other styles draw.
    [[nodiscard]] const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    // The mesh the textured styles draw.
    [[nodiscard]] const std::shared_ptr<const Mesh>& texturedMesh() const { return textured_; }

    [[nodiscard]] const std::string& name() const override { return name_; }
    [[nodiscard]] std::vector<DrawItem> items(const Showing& showing) const override;

  private:
    std::string name_;
    std::shared_ptr<const Mesh> mesh_;
    std::shared_ptr<const Mesh> textured_;
};

}  // namespace igstudio
