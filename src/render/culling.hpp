#pragma once

#include <glm/mat4x4.hpp>

namespace igstudio {

// Back faces of a closed mesh facing outward are always hidden behind its front faces, so they
// are not drawn: about half the triangles of such a mesh never reach the rasteriser. A model
// matrix that mirrors turns the triangles' counter-clockwise order into clockwise. The fill and
// the ID pass cull alike, so a pick finds what the fill shows.
void cullBackFacesIfClosed(bool closed, const glm::mat4& model);
void stopCulling();

}  // namespace igstudio
