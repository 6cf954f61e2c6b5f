#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/shown_object.hpp"

namespace igstudio {

// An n x n array of copies of one object (key a, + and -), in the XY plane, row 0 at the top as
// the array is read. Neighbours are three of the object's framed radii apart. Each copy is a
// pickable object of its own (DrawItem::pickObject) numbering its triangles from 0, and picking
// one turns the camera to orbit it. The viewer shows a single object as an array of one, which
// places it where it is and numbers it the same way.
class ShownArray final : public ShownObject {
  public:
    // `object` must outlive the array; `rows` is at least 1.
    ShownArray(const ShownObject& object, int rows);

    [[nodiscard]] int rows() const { return rows_; }
    [[nodiscard]] std::uint32_t copies() const;

    [[nodiscard]] const std::string& name() const override { return object_.name(); }
    // Every copy's items, placed and numbered.
    [[nodiscard]] std::vector<DrawItem> items(const Showing& showing) const override;
    // The box of all copies.
    [[nodiscard]] Bounds framingBounds(const Showing& showing) const override;
    [[nodiscard]] std::optional<Framed> frame(const Showing& showing,
                                              const FramingRequest& request) const override;
    void appendNodeAxes(const Showing& showing, const glm::mat4& place,
                        std::vector<NodeAxes>& out) const override;
    // One copy's: an array of a model draws its lines as long as the model does alone.
    [[nodiscard]] float normalLength(const Showing& showing) const override;
    [[nodiscard]] float nodeAxesLength(const Showing& showing) const override;
    [[nodiscard]] std::optional<glm::vec3> pickedCentre(const Showing& showing,
                                                        std::uint32_t copy) const override;

  private:
    // The distance between neighbours, from the object's framed box (so that the crane's array
    // keeps its spacing whatever its pose), and where copy `copy` sits.
    [[nodiscard]] float step(const Showing& showing) const;
    [[nodiscard]] glm::vec3 offset(std::uint32_t copy, float step) const;

    const ShownObject& object_;
    int rows_ = 1;
};

}  // namespace igstudio
