#pragma once

namespace igstudio {

// How a texture is sampled, as a glTF sampler says it (the same choices as OpenGL's). The
// defaults are what igstudio uses where a file has no sampler (OBJ, PLY, --texture): repeat in
// both directions, linear filtering between the mipmap levels.
enum class TextureWrap { Repeat, MirroredRepeat, ClampToEdge };
enum class TextureFilter { Nearest, Linear };

struct TextureSampler {
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    TextureFilter magnify = TextureFilter::Linear;
    TextureFilter minify = TextureFilter::Linear;
    bool mipmaps = true;
    TextureFilter betweenMipmaps = TextureFilter::Linear;  // only with mipmaps

    friend bool operator==(const TextureSampler&, const TextureSampler&) = default;
};

// The sampler of a glTF sampler object's numbers (its wrapS, wrapT, magFilter, minFilter: the
// OpenGL enums, -1 where the file leaves them out).
[[nodiscard]] TextureSampler gltfSampler(int wrapS, int wrapT, int magFilter, int minFilter);

}  // namespace igstudio
