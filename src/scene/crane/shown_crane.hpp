#pragma once

#include <string>
#include <vector>

#include "scene/crane/crane.hpp"
#include "scene/shown_object.hpp"

namespace igstudio {

// The crane as the viewer shows it (object 7): its parts lit in their own colours, framed by the
// envelope of all its poses so that animating it never moves the camera, one frames-view node per
// transform node (those driven by a degree of freedom in its colour), and shorter normals for its
// thin members.
class ShownCrane final : public ShownObject {
  public:
    ShownCrane();

    [[nodiscard]] Crane& crane() { return crane_; }
    [[nodiscard]] const Crane& crane() const { return crane_; }

    [[nodiscard]] const std::string& name() const override { return name_; }
    [[nodiscard]] std::vector<DrawItem> items(const Showing& showing) const override;
    [[nodiscard]] Bounds framingBounds(const Showing& showing) const override;
    [[nodiscard]] std::optional<Framed> frame(const Showing& showing,
                                              const FramingRequest& request) const override;
    void appendNodeAxes(const Showing& showing, const glm::mat4& place,
                        std::vector<NodeAxes>& out) const override;
    [[nodiscard]] float normalLength(const Showing& showing) const override;

  private:
    std::string name_ = "crane";
    Crane crane_;
    // Crane::envelope, which depends on the degrees of freedom's ranges and not on the pose.
    Bounds envelope_;
};

}  // namespace igstudio
