#include "render/gl_errors.hpp"

#include <cstdio>

#include "render/gl.hpp"

namespace igstudio {

namespace {

std::string passName(RenderPass pass) {
    switch (pass) {
        case RenderPass::Setup:
            return "setting up";
        case RenderPass::Fill:
            return "the fill pass";
        case RenderPass::Lines:
            return "the lines pass";
        case RenderPass::Points:
            return "the points pass";
        case RenderPass::Axes:
            return "the axes pass";
        case RenderPass::Pick:
            return "the pick pass";
        case RenderPass::HelpOverlay:
            return "the help overlay pass";
        case RenderPass::InspectionBox:
            return "the inspection box pass";
        case RenderPass::MessagePanel:
            return "the message panel pass";
        case RenderPass::UserPixel:
            return "the user's pixel pass";
        case RenderPass::Resolve:
            return "the resolve pass";
        case RenderPass::Normals:
            return "the normals pass";
        case RenderPass::NodeFrames:
            return "the frames pass";
        case RenderPass::PickBuffer:
            return "the pick buffer pass";
    }
    return "an unknown pass";
}

}  // namespace

void GlErrors::check(RenderPass pass) {
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
        char code[16];
        std::snprintf(code, sizeof(code), "%04X", error);
        errors_.push_back("GL error 0x" + std::string(code) +
                          (pass == RenderPass::Setup ? " while " : " after ") + passName(pass));
    }
}

std::vector<std::string> GlErrors::take() {
    std::vector<std::string> errors;
    errors.swap(errors_);
    return errors;
}

}  // namespace igstudio
