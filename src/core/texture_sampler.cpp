#include "core/texture_sampler.hpp"

namespace igstudio {
namespace {

// The numbers glTF uses, which are OpenGL's.
constexpr int kNearest = 9728;
constexpr int kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984;
constexpr int kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071;
constexpr int kMirroredRepeat = 33648;

// Anything else (10497, left out or not a wrap mode) is glTF's default, repeat.
TextureWrap wrapOf(int mode) {
    switch (mode) {
        case kClampToEdge:
            return TextureWrap::ClampToEdge;
        case kMirroredRepeat:
            return TextureWrap::MirroredRepeat;
        default:
            return TextureWrap::Repeat;
    }
}

}  // namespace

TextureSampler gltfSampler(int wrapS, int wrapT, int magFilter, int minFilter) {
    TextureSampler sampler;
    sampler.wrapS = wrapOf(wrapS);
    sampler.wrapT = wrapOf(wrapT);
    sampler.magnify = magFilter == kNearest ? TextureFilter::Nearest : TextureFilter::Linear;
    // A filter left out is the reader's choice: igstudio's default, trilinear.
    switch (minFilter) {
        case kNearest:
        case kLinear:
            sampler.minify = minFilter == kNearest ? TextureFilter::Nearest : TextureFilter::Linear;
            sampler.mipmaps = false;
            break;
        case kNearestMipmapNearest:
        case kNearestMipmapLinear:
            sampler.minify = TextureFilter::Nearest;
            sampler.betweenMipmaps =
                minFilter == kNearestMipmapNearest ? TextureFilter::Nearest : TextureFilter::Linear;
            break;
        case kLinearMipmapNearest:
            sampler.betweenMipmaps = TextureFilter::Nearest;
            break;
        case kLinearMipmapLinear:
        default:
            break;
    }
    return sampler;
}

}  // namespace igstudio
