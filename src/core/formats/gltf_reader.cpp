#include "core/formats/gltf_reader.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <optional>

#include "core/formats/gltf_messages.hpp"
#include "core/formats/gltf_texture_transform.hpp"
#include "core/load_error.hpp"

namespace igstudio {
namespace {

constexpr int kMaxNodeDepth = 256;
// An accessor without a buffer view is zeros (and its sparse elements): its count is not bound
// by the file's size, so it is bound here (2^24 elements: 16M vertices).
constexpr std::size_t kMaxViewlessElements = std::size_t{1} << 24;

std::string where(const char* array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

class GltfFlattener {
  public:
    GltfFlattener(const tinygltf::Model& model, std::string source, ModelReadResult& result)
        : model_(model), source_(std::move(source)), result_(result) {}

    void flatten() {
        if (model_.scenes.empty()) {
            // No scene: every mesh, untransformed.
            for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
                addMesh(static_cast<int>(m), glm::mat4(1.0F));
            }
        } else {
            const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (static_cast<std::size_t>(scene) >= model_.scenes.size()) {
                fail("scene", "names scene " + std::to_string(scene) + " of " +
                                  std::to_string(model_.scenes.size()));
            }
            for (const int node : model_.scenes[static_cast<std::size_t>(scene)].nodes) {
                addNode(node, glm::mat4(1.0F), 0);
            }
        }
        finish();
    }

  private:
    struct Part {
        std::vector<glm::vec3> positions, normals;
        std::vector<glm::vec2> texcoords;
        std::vector<glm::vec4> colors;
        std::vector<glm::uvec2> lines;
        std::vector<glm::uvec3> triangles;
        int texture = -1;  // in result_.textures
        bool doubleSided = false;
    };

    // The texture coordinates a material's base colour texture reads: their set (TEXCOORD_n)
    // and their KHR_texture_transform.
    struct BaseColourCoordinates {
        int set = 0;
        std::optional<TextureTransform> transform;
    };

    BaseColourCoordinates baseColourCoordinates(const tinygltf::Material& material,
                                                const std::string& name) const {
        const tinygltf::TextureInfo& texture = material.pbrMetallicRoughness.baseColorTexture;
        if (texture.index < 0) {
            return {};
        }
        BaseColourCoordinates coordinates;
        coordinates.transform = readTextureTransform(
            texture.extensions,
            source_ + ": " + name + ".pbrMetallicRoughness.baseColorTexture.extensions");
        coordinates.set = coordinates.transform && coordinates.transform->texCoord
                              ? *coordinates.transform->texCoord
                              : std::max(texture.texCoord, 0);
        return coordinates;
    }

    [[noreturn]] void fail(const std::string& object, const std::string& message) const {
        throw LoadError(source_ + ": " + object + ": " + message);
    }

    static glm::mat4 localTransform(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::mat4 matrix;
            for (int i = 0; i < 16; ++i) {
                glm::value_ptr(matrix)[i] =
                    static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
            }
            return matrix;
        }
        glm::mat4 matrix(1.0F);
        if (node.translation.size() == 3) {
            matrix[3] = glm::vec4(static_cast<float>(node.translation[0]),
                                  static_cast<float>(node.translation[1]),
                                  static_cast<float>(node.translation[2]), 1.0F);
        }
        if (node.rotation.size() == 4) {
            const glm::quat q(
                static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
            matrix = matrix * glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) {
            matrix = matrix * glm::mat4(glm::vec4(static_cast<float>(node.scale[0]), 0, 0, 0),
                                        glm::vec4(0, static_cast<float>(node.scale[1]), 0, 0),
                                        glm::vec4(0, 0, static_cast<float>(node.scale[2]), 0),
                                        glm::vec4(0, 0, 0, 1));
        }
        return matrix;
    }

    void addNode(int index, const glm::mat4& parent, int depth) {
        if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size()) {
            fail("nodes", "node " + std::to_string(index) + " does not exist (there are " +
                              std::to_string(model_.nodes.size()) + ")");
        }
        if (depth > kMaxNodeDepth) {
            fail(where("nodes", static_cast<std::size_t>(index)),
                 "the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) +
                     " levels (a cycle?)");
        }
        const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
        const glm::mat4 transform = parent * localTransform(node);
        for (int i = 0; i < 16; ++i) {
            if (!std::isfinite(glm::value_ptr(transform)[i])) {
                fail(where("nodes", static_cast<std::size_t>(index)),
                     "its transform (with its parents') is not finite or is out of the float "
                     "range");
            }
        }
        if (node.mesh >= 0) {
            addMesh(node.mesh, transform);
        }
        for (const int child : node.children) {
            addNode(child, transform, depth + 1);
        }
    }

    // Normalised integer components to floats.
    void convertComponents(const tinygltf::Accessor& accessor, const std::string& name,
                           const std::string& what, std::vector<float>& values) const {
        const int components =
            tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        forEachComponent(accessor, name, [&](std::size_t i, const unsigned char* data) {
            float value = 0.0F;
            switch (accessor.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT:
                    std::memcpy(&value, data, 4);
                    break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                    value = static_cast<float>(*data) / 255.0F;
                    break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    std::uint16_t v = 0;
                    std::memcpy(&v, data, 2);
                    value = static_cast<float>(v) / 65535.0F;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_BYTE:
                    value = std::max(static_cast<float>(static_cast<signed char>(*data)) / 127.0F,
                                     -1.0F);
                    break;
                case TINYGLTF_COMPONENT_TYPE_SHORT: {
                    std::int16_t v = 0;
                    std::memcpy(&v, data, 2);
                    value = std::max(static_cast<float>(v) / 32767.0F, -1.0F);
                    break;
                }
                default:
                    fail(name, what + " has a component type igstudio does not read");
            }
            if (!std::isfinite(value)) {
                fail(name, what + " element " +
                               std::to_string(i / static_cast<std::size_t>(components)) +
                               " is not finite");
            }
            values[i] = value;
        });
    }

    // An accessor's elements as floats (normalised integers mapped to [0, 1] or [-1, 1]).
    std::vector<float> readFloats(int accessorIndex, int type, const std::string& what) const {
        const tinygltf::Accessor& accessor = checkedAccessor(accessorIndex, what);
        const std::string name = where("accessors", static_cast<std::size_t>(accessorIndex));
        if (accessor.type != type &&
            !(type == TINYGLTF_TYPE_VEC4 && accessor.type == TINYGLTF_TYPE_VEC3)) {
            fail(name, what + " has the wrong element type");
        }
        const int components =
            tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        std::vector<float> values(accessor.count * static_cast<std::size_t>(components));
        if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            copyElements(accessor, name, values.data());
            for (std::size_t i = 0; i < values.size(); ++i) {
                if (!std::isfinite(values[i])) {
                    fail(name, what + " element " +
                                   std::to_string(i / static_cast<std::size_t>(components)) +
                                   " is not finite");
                }
            }
        } else {
            convertComponents(accessor, name, what, values);
        }
        if (type == TINYGLTF_TYPE_VEC4 && accessor.type == TINYGLTF_TYPE_VEC3) {
            std::vector<float> rgba;
            rgba.reserve(accessor.count * 4);
            for (std::size_t i = 0; i < accessor.count; ++i) {
                rgba.insert(rgba.end(), values.begin() + static_cast<std::ptrdiff_t>(i * 3),
                            values.begin() + static_cast<std::ptrdiff_t>(i * 3 + 3));
                rgba.push_back(1.0F);
            }
            return rgba;
        }
        return values;
    }

    std::vector<std::uint32_t> readIndices(int accessorIndex) const {
        const tinygltf::Accessor& accessor = checkedAccessor(accessorIndex, "indices");
        const std::string name = where("accessors", static_cast<std::size_t>(accessorIndex));
        if (accessor.type != TINYGLTF_TYPE_SCALAR) {
            fail(name, "indices must be scalars");
        }
        std::vector<std::uint32_t> indices(accessor.count);
        if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            copyElements(accessor, name, indices.data());
            return indices;
        }
        forEachComponent(accessor, name, [&](std::size_t i, const unsigned char* data) {
            switch (accessor.componentType) {
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                    indices[i] = *data;
                    break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    std::uint16_t v = 0;
                    std::memcpy(&v, data, 2);
                    indices[i] = v;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
                    std::memcpy(&indices[i], data, 4);
                    break;
                default:
                    fail(name, "indices must be unsigned bytes, shorts or ints");
            }
        });
        return indices;
    }

    const tinygltf::Accessor& checkedAccessor(int index, const std::string& what) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size()) {
            fail("accessors",
                 what + " names accessor " + std::to_string(index) + ", which does not exist");
        }
        return model_.accessors[static_cast<std::size_t>(index)];
    }

    // Where an accessor's elements are, once checked to lie inside its view and buffer.
    struct Located {
        const unsigned char* base = nullptr;
        std::shared_ptr<const std::vector<unsigned char>>
            owned;  // what `base` points into, if ours
        std::size_t stride = 0;
        std::size_t elementBytes = 0;
        int components = 0;
        int componentBytes = 0;
    };

    // Calls visit(component number, its bytes) for every component.
    template <class Visit>
    void forEachComponent(const tinygltf::Accessor& accessor, const std::string& name,
                          Visit visit) const {
        const Located at = locate(accessor, name);
        for (std::size_t e = 0; e < accessor.count; ++e) {
            for (int c = 0; c < at.components; ++c) {
                visit(e * static_cast<std::size_t>(at.components) + static_cast<std::size_t>(c),
                      at.base + e * at.stride + static_cast<std::size_t>(c * at.componentBytes));
            }
        }
    }

    // Copies whole elements whose bytes are already the output's (floats, 32-bit indices).
    void copyElements(const tinygltf::Accessor& accessor, const std::string& name,
                      void* out) const {
        const Located at = locate(accessor, name);
        auto* bytes = static_cast<unsigned char*>(out);
        for (std::size_t e = 0; e < accessor.count; ++e) {
            std::memcpy(bytes + e * at.elementBytes, at.base + e * at.stride, at.elementBytes);
        }
    }

    // An attribute as glm vectors: float accessors are copied straight into them (no float
    // array in between: fresh memory costs here, see MACHINE-NOTES), others converted.
    template <class Vec>
    std::vector<Vec> readVectors(int accessorIndex, int type, const std::string& what) const {
        const tinygltf::Accessor& accessor = checkedAccessor(accessorIndex, what);
        if (accessor.type != type || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
            return toVectors<Vec>(readFloats(accessorIndex, type, what));
        }
        const std::string name = where("accessors", static_cast<std::size_t>(accessorIndex));
        std::vector<Vec> out(accessor.count);
        copyElements(accessor, name, out.data());
        for (std::size_t i = 0; i < out.size(); ++i) {
            for (int c = 0; c < Vec::length(); ++c) {
                if (!std::isfinite(out[i][c])) {
                    fail(name, what + " element " + std::to_string(i) + " is not finite");
                }
            }
        }
        return out;
    }

    // A sparse accessor's elements: its buffer view's (zeros without one), with the listed
    // elements replaced, in an array of its own.
    Located locate(const tinygltf::Accessor& accessor, const std::string& name) const {
        Located at = locateDense(accessor, name);
        if (!accessor.sparse.isSparse && (accessor.count == 0 || at.base != nullptr)) {
            return at;
        }
        auto dense = std::make_shared<std::vector<unsigned char>>(accessor.count * at.elementBytes);
        for (std::size_t e = 0; e < accessor.count && at.base != nullptr; ++e) {
            std::memcpy(dense->data() + e * at.elementBytes, at.base + e * at.stride,
                        at.elementBytes);
        }
        if (accessor.sparse.isSparse) {
            replaceSparseElements(accessor, name, at.elementBytes, *dense);
        }
        at.base = dense->data();
        at.stride = at.elementBytes;
        at.owned = std::move(dense);
        return at;
    }

    void replaceSparseElements(const tinygltf::Accessor& accessor, const std::string& name,
                               std::size_t elementBytes, std::vector<unsigned char>& dense) const {
        const auto& sparse = accessor.sparse;
        if (sparse.count <= 0 || static_cast<std::size_t>(sparse.count) > accessor.count) {
            fail(name, "its sparse count " + std::to_string(sparse.count) +
                           " is not between 1 and its count " + std::to_string(accessor.count));
        }
        const auto count = static_cast<std::size_t>(sparse.count);
        const int indexBytes =
            sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
            : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
            : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                     : 0;
        if (indexBytes == 0) {
            fail(name, "its sparse indices must be unsigned bytes, shorts or ints");
        }
        const unsigned char* indices =
            viewBytes(sparse.indices.bufferView, sparse.indices.byteOffset,
                      count * static_cast<std::size_t>(indexBytes), name, "its sparse indices");
        const unsigned char* values = viewBytes(sparse.values.bufferView, sparse.values.byteOffset,
                                                count * elementBytes, name, "its sparse values");
        for (std::size_t i = 0; i < count; ++i) {
            std::uint32_t index = 0;
            std::memcpy(&index, indices + i * static_cast<std::size_t>(indexBytes),
                        static_cast<std::size_t>(indexBytes));  // little endian, as glTF is
            if (index >= accessor.count) {
                fail(name, "sparse index " + std::to_string(i) + " is " + std::to_string(index) +
                               ", past its " + std::to_string(accessor.count) + " elements");
            }
            std::memcpy(dense.data() + index * elementBytes, values + i * elementBytes,
                        elementBytes);
        }
    }

    // `size` bytes from `offset` in buffer view `viewIndex`, checked to be there.
    const unsigned char* viewBytes(int viewIndex, int offset, std::size_t size,
                                   const std::string& name, const std::string& what) const {
        if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model_.bufferViews.size()) {
            fail(name, what + " name buffer view " + std::to_string(viewIndex) +
                           ", which does not exist");
        }
        const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(viewIndex)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size()) {
            fail(where("bufferViews", static_cast<std::size_t>(viewIndex)),
                 "names buffer " + std::to_string(view.buffer) + ", which does not exist");
        }
        const std::vector<unsigned char>& buffer =
            model_.buffers[static_cast<std::size_t>(view.buffer)].data;
        if (offset < 0 || view.byteOffset > buffer.size() ||
            view.byteLength > buffer.size() - view.byteOffset ||
            static_cast<std::size_t>(offset) > view.byteLength ||
            size > view.byteLength - static_cast<std::size_t>(offset)) {
            fail(name, what + ", " + std::to_string(size) + " bytes from byte " +
                           std::to_string(offset) + ", do not fit in buffer view " +
                           std::to_string(viewIndex) + " (" + std::to_string(view.byteLength) +
                           " bytes) of a " + std::to_string(buffer.size()) + "-byte buffer");
        }
        return buffer.data() + view.byteOffset + static_cast<std::size_t>(offset);
    }

    // Where the accessor's own buffer view has its elements; a null base when it has none.
    Located locateDense(const tinygltf::Accessor& accessor, const std::string& name) const {
        const int componentBytes =
            tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
        const int components =
            tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        if (componentBytes <= 0 || components <= 0) {
            fail(name, "unknown component or element type");
        }
        Located at;
        at.components = components;
        at.componentBytes = componentBytes;
        at.elementBytes =
            static_cast<std::size_t>(componentBytes) * static_cast<std::size_t>(components);
        if (accessor.count == 0) {
            return at;
        }
        if (accessor.bufferView < 0) {
            // No buffer view: zeros (the spec's default, which sparse elements may replace).
            if (accessor.count > kMaxViewlessElements) {
                fail(name, std::to_string(accessor.count) +
                               " elements without a buffer view: more than igstudio makes up");
            }
            return at;
        }
        if (static_cast<std::size_t>(accessor.bufferView) >= model_.bufferViews.size()) {
            fail(name, "names buffer view " + std::to_string(accessor.bufferView) +
                           ", which does not exist");
        }
        const tinygltf::BufferView& view =
            model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size()) {
            fail(where("bufferViews", static_cast<std::size_t>(accessor.bufferView)),
                 "names buffer " + std::to_string(view.buffer) + ", which does not exist");
        }
        const std::vector<unsigned char>& buffer =
            model_.buffers[static_cast<std::size_t>(view.buffer)].data;
        const std::size_t elementBytes =
            static_cast<std::size_t>(componentBytes) * static_cast<std::size_t>(components);
        const std::size_t stride = view.byteStride == 0 ? elementBytes : view.byteStride;
        // Only read after the checks before it passed, so it cannot overflow.
        const auto span = [&] {
            return static_cast<std::uint64_t>(stride) * (accessor.count - 1) + elementBytes;
        };
        if (stride < elementBytes || stride > buffer.size() || accessor.count > buffer.size() ||
            view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset ||
            accessor.byteOffset > view.byteLength ||
            span() > view.byteLength - accessor.byteOffset) {
            fail(name, std::to_string(accessor.count) + " elements of " +
                           std::to_string(elementBytes) + " bytes from byte " +
                           std::to_string(view.byteOffset + accessor.byteOffset) +
                           " do not fit in buffer view " + std::to_string(accessor.bufferView) +
                           " (" + std::to_string(view.byteLength) + " bytes) of a " +
                           std::to_string(buffer.size()) + "-byte buffer");
        }
        at.base = buffer.data() + view.byteOffset + accessor.byteOffset;
        at.stride = stride;
        at.elementBytes = elementBytes;
        return at;
    }

    template <class Vec>
    static std::vector<Vec> toVectors(const std::vector<float>& values) {
        constexpr int n = Vec::length();
        static_assert(sizeof(Vec) == n * sizeof(float));
        std::vector<Vec> out(values.size() / n);
        std::memcpy(out.data(), values.data(), out.size() * sizeof(Vec));
        return out;
    }

    // The model texture of a material's base colour image, added when first named; -1 where
    // it has none that could be read. The image stays encoded (see keepEncodedImage).
    int textureSlot(const tinygltf::Material& material) {
        const int texture = material.pbrMetallicRoughness.baseColorTexture.index;
        if (texture < 0 || static_cast<std::size_t>(texture) >= model_.textures.size()) {
            return -1;
        }
        const auto [found, added] = textureSlots_.try_emplace(texture, -1);
        if (!added) {
            return found->second;
        }
        const tinygltf::Texture& entry = model_.textures[static_cast<std::size_t>(texture)];
        if (entry.source < 0 || static_cast<std::size_t>(entry.source) >= model_.images.size()) {
            return -1;
        }
        const tinygltf::Image& image = model_.images[static_cast<std::size_t>(entry.source)];
        if (image.image.empty()) {
            return -1;  // an image file that is not there: tinygltf warned
        }
        ModelTexture out;
        out.origin = where("images", static_cast<std::size_t>(entry.source)) +
                     (image.uri.empty() ? std::string() : " (" + image.uri + ")");
        out.encoded = image.image;
        if (entry.sampler >= 0 &&
            static_cast<std::size_t>(entry.sampler) < model_.samplers.size()) {
            const tinygltf::Sampler& s = model_.samplers[static_cast<std::size_t>(entry.sampler)];
            out.sampler = gltfSampler(s.wrapS, s.wrapT, s.magFilter, s.minFilter);
        }
        found->second = static_cast<int>(result_.textures.size());
        result_.textures.push_back(std::move(out));
        return found->second;
    }

    void addMesh(int meshIndex, const glm::mat4& transform) {
        if (meshIndex < 0 || static_cast<std::size_t>(meshIndex) >= model_.meshes.size()) {
            fail("nodes",
                 "a node names mesh " + std::to_string(meshIndex) + ", which does not exist");
        }
        const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(meshIndex)];
        const glm::mat3 normalMatrix = normalTransform(glm::mat3(transform));
        const bool mirrored = glm::determinant(glm::mat3(transform)) < 0.0F;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = mesh.primitives[p];
            const std::string name =
                where("meshes", static_cast<std::size_t>(meshIndex)) + "." + where("primitives", p);
            const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
            const bool points = mode == TINYGLTF_MODE_POINTS;
            const bool lines = mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
                               mode == TINYGLTF_MODE_LINE_STRIP;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN && !points && !lines) {
                ++skippedPrimitives_;
                continue;
            }
            const auto attribute = [&](const char* key) {
                const auto found = primitive.attributes.find(key);
                return found == primitive.attributes.end() ? -1 : found->second;
            };
            if (attribute("POSITION") < 0) {
                fail(name, "has no POSITION attribute");
            }
            Part part;
            part.positions =
                readVectors<glm::vec3>(attribute("POSITION"), TINYGLTF_TYPE_VEC3, "POSITION");
            const std::size_t count = part.positions.size();
            const auto sameCount = [&](const auto& values, const char* what) {
                if (values.size() != count) {
                    fail(name, std::string(what) + " has " + std::to_string(values.size()) +
                                   " elements, POSITION " + std::to_string(count));
                }
            };
            if (attribute("NORMAL") >= 0) {
                part.normals =
                    readVectors<glm::vec3>(attribute("NORMAL"), TINYGLTF_TYPE_VEC3, "NORMAL");
                sameCount(part.normals, "NORMAL");
            }
            const tinygltf::Material* material =
                primitive.material >= 0 &&
                        static_cast<std::size_t>(primitive.material) < model_.materials.size()
                    ? &model_.materials[static_cast<std::size_t>(primitive.material)]
                    : nullptr;
            // Without a material a primitive has glTF's default one, single-sided too.
            part.doubleSided = material != nullptr && material->doubleSided;
            const BaseColourCoordinates coordinates =
                material != nullptr
                    ? baseColourCoordinates(
                          *material,
                          where("materials", static_cast<std::size_t>(primitive.material)))
                    : BaseColourCoordinates{};
            const std::string texcoordName = "TEXCOORD_" + std::to_string(coordinates.set);
            if (attribute(texcoordName.c_str()) >= 0) {
                part.texcoords = readVectors<glm::vec2>(attribute(texcoordName.c_str()),
                                                        TINYGLTF_TYPE_VEC2, texcoordName);
                sameCount(part.texcoords, texcoordName.c_str());
                for (glm::vec2& uv : part.texcoords) {
                    if (coordinates.transform) {
                        uv = coordinates.transform->apply(uv);
                    }
                    // glTF's v runs down the image, igstudio's (OpenGL's) up.
                    uv.y = 1.0F - uv.y;
                }
            } else if (coordinates.set != 0) {
                result_.warnings.push_back(
                    source_ + ": " + name + ": its material's base colour texture reads " +
                    texcoordName + ", which it does not have: drawn without the texture");
            }
            if (attribute("COLOR_0") >= 0) {
                part.colors =
                    readVectors<glm::vec4>(attribute("COLOR_0"), TINYGLTF_TYPE_VEC4, "COLOR_0");
                sameCount(part.colors, "COLOR_0");
            }
            vertexColours_ = vertexColours_ || !part.colors.empty();
            if (material != nullptr) {
                if (!part.texcoords.empty()) {
                    part.texture = textureSlot(*material);
                }
                const std::vector<double>& factor = material->pbrMetallicRoughness.baseColorFactor;
                const glm::vec4 color = factor.size() == 4
                                            ? glm::vec4(factor[0], factor[1], factor[2], factor[3])
                                            : glm::vec4(1.0F);
                // COLOR_0 times the factor, per vertex; the textured styles multiply in the
                // texture, as the glTF spec's base colour is.
                if (!part.colors.empty()) {
                    for (glm::vec4& vertex : part.colors) {
                        vertex *= color;
                    }
                } else if (color != glm::vec4(1.0F)) {
                    part.colors.assign(count, color);
                }
            }
            // A points primitive gives its vertices and no triangles: a model of points only
            // is a point cloud, drawn as a PLY one is; beside triangles they are the points
            // layer's. A lines primitive gives segments (Mesh::lines), drawn in every style.
            if (lines) {
                addLines(part, primitiveIndices(primitive, count), mode, name);
            } else if (!points) {
                addTriangles(part, primitiveIndices(primitive, count), mode, name);
            }
            if (transform != glm::mat4(1.0F)) {
                transformPart(part, transform, normalMatrix, name);
            }
            if (mirrored) {
                for (glm::uvec3& triangle : part.triangles) {
                    std::swap(triangle.y, triangle.z);
                }
            }
            parts_.push_back(std::move(part));
        }
    }

    std::vector<std::uint32_t> primitiveIndices(const tinygltf::Primitive& primitive,
                                                std::size_t count) const {
        if (primitive.indices >= 0) {
            return readIndices(primitive.indices);
        }
        std::vector<std::uint32_t> indices(count);
        for (std::size_t i = 0; i < count; ++i) {
            indices[i] = static_cast<std::uint32_t>(i);
        }
        return indices;
    }

    // The matrix that carries normals: the cofactor matrix, which is the inverse transpose
    // times the determinant, signed so that normals keep their side. Unlike the inverse it
    // exists for singular transforms too (a zero scale hides a node; a flattening one maps
    // every normal to the plane's), so no normal becomes NaN.
    // It is taken of the matrix divided by its largest entry (which changes no direction), so
    // that huge or tiny scales neither overflow nor underflow.
    static glm::mat3 normalTransform(const glm::mat3& transform) {
        float largest = 0.0F;
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) {
                largest = std::max(largest, std::abs(transform[c][r]));
            }
        }
        const glm::mat3 linear = largest > 0.0F ? transform / largest : transform;
        const glm::mat3 cofactor(glm::cross(linear[1], linear[2]), glm::cross(linear[2], linear[0]),
                                 glm::cross(linear[0], linear[1]));
        return glm::determinant(linear) < 0.0F ? -cofactor : cofactor;
    }

    void transformPart(Part& part, const glm::mat4& transform, const glm::mat3& normalMatrix,
                       const std::string& name) const {
        for (glm::vec3& position : part.positions) {
            position = glm::vec3(transform * glm::vec4(position, 1.0F));
            if (!std::isfinite(position.x) || !std::isfinite(position.y) ||
                !std::isfinite(position.z)) {
                fail(name, "a position moved by its node's transform is out of the float range");
            }
        }
        for (glm::vec3& normal : part.normals) {
            normal = normalMatrix * normal;
            const float length = glm::length(normal);
            // A normal a singular transform collapses stays zero: its triangles have no area.
            normal = length > 0.0F && std::isfinite(length) ? normal / length : glm::vec3(0.0F);
        }
    }

    void addTriangles(Part& part, const std::vector<std::uint32_t>& indices, int mode,
                      const std::string& name) {
        const std::size_t count = part.positions.size();
        part.triangles.reserve(mode == TINYGLTF_MODE_TRIANGLES ? indices.size() / 3
                                                               : indices.size());
        const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (a >= count || b >= count || c >= count) {
                droppedTriangles_.add(name, std::max({a, b, c}), count);
                return;
            }
            part.triangles.emplace_back(a, b, c);
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
                add(indices[i], indices[i + 1], indices[i + 2]);
            }
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (std::size_t i = 0; i + 2 < indices.size(); ++i) {
                if (i % 2 == 0) {
                    add(indices[i], indices[i + 1], indices[i + 2]);
                } else {
                    add(indices[i + 1], indices[i], indices[i + 2]);
                }
            }
        } else {
            for (std::size_t i = 1; i + 1 < indices.size(); ++i) {
                add(indices[0], indices[i], indices[i + 1]);
            }
        }
        faces_ += mode == TINYGLTF_MODE_TRIANGLES ? indices.size() / 3
                                                  : (indices.size() >= 3 ? indices.size() - 2 : 0);
    }

    // LINES pairs its indices; LINE_STRIP joins each to the next, LINE_LOOP the last to the
    // first as well. A segment past the vertices is dropped and counted as a triangle is.
    void addLines(Part& part, const std::vector<std::uint32_t>& indices, int mode,
                  const std::string& name) {
        const std::size_t count = part.positions.size();
        const auto add = [&](std::uint32_t a, std::uint32_t b) {
            if (a >= count || b >= count) {
                droppedLines_.add(name, std::max(a, b), count);
                return;
            }
            part.lines.emplace_back(a, b);
        };
        if (mode == TINYGLTF_MODE_LINE) {
            for (std::size_t i = 0; i + 1 < indices.size(); i += 2) {
                add(indices[i], indices[i + 1]);
            }
            return;
        }
        for (std::size_t i = 0; i + 1 < indices.size(); ++i) {
            add(indices[i], indices[i + 1]);
        }
        if (mode == TINYGLTF_MODE_LINE_LOOP && indices.size() > 2) {
            add(indices.back(), indices.front());
        }
    }

    // One range per run of parts with the same texture and sides; none when no part has a
    // texture or is single-sided.
    std::vector<MaterialRange> materialRanges() const {
        std::vector<MaterialRange> ranges;
        bool needed = false;
        std::uint32_t first = 0;
        for (const Part& part : parts_) {
            const auto count = static_cast<std::uint32_t>(part.triangles.size());
            if (count == 0) {
                continue;
            }
            if (!ranges.empty() && ranges.back().texture == part.texture &&
                ranges.back().doubleSided == part.doubleSided) {
                ranges.back().triangleCount += count;
            } else {
                ranges.push_back({first, count, part.texture, part.doubleSided});
            }
            first += count;
            needed = needed || part.texture >= 0 || !part.doubleSided;
        }
        return needed ? ranges : std::vector<MaterialRange>{};
    }

    // Merges the parts: an optional array is kept when any part has it, filled where another
    // lacks it (normals only when every part has them; the rest are computed).
    void finish() {
        bool normals = !parts_.empty();
        bool texcoords = false;
        bool colors = false;
        for (const Part& part : parts_) {
            normals = normals && !part.normals.empty();
            texcoords = texcoords || !part.texcoords.empty();
            colors = colors || !part.colors.empty();
        }
        Mesh& mesh = result_.mesh;
        mesh.materialRanges = materialRanges();
        result_.materialColours = colors && !vertexColours_;
        if (parts_.size() == 1) {
            // One primitive, the common case: its arrays become the mesh's.
            Part& part = parts_.front();
            mesh.positions = std::move(part.positions);
            mesh.normals = std::move(part.normals);
            mesh.texcoords = std::move(part.texcoords);
            mesh.colors = std::move(part.colors);
            mesh.triangles = std::move(part.triangles);
            mesh.lines = std::move(part.lines);
            parts_.clear();
        }
        for (const Part& part : parts_) {
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            if (mesh.positions.size() + part.positions.size() > 0xFFFFFFFFULL) {
                fail("meshes", "more than 2^32 vertices in all");
            }
            mesh.positions.insert(mesh.positions.end(), part.positions.begin(),
                                  part.positions.end());
            if (normals) {
                mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
            }
            if (texcoords) {
                if (part.texcoords.empty()) {
                    mesh.texcoords.resize(mesh.positions.size(), glm::vec2(0.0F));
                } else {
                    mesh.texcoords.insert(mesh.texcoords.end(), part.texcoords.begin(),
                                          part.texcoords.end());
                }
            }
            if (colors) {
                if (part.colors.empty()) {
                    mesh.colors.resize(mesh.positions.size(), glm::vec4(1.0F));
                } else {
                    mesh.colors.insert(mesh.colors.end(), part.colors.begin(), part.colors.end());
                }
            }
            for (const glm::uvec3& triangle : part.triangles) {
                mesh.triangles.push_back(triangle + glm::uvec3(base));
            }
            for (const glm::uvec2& line : part.lines) {
                mesh.lines.push_back(line + glm::uvec2(base));
            }
        }
        result_.faceCount = faces_;
        result_.droppedFaces = droppedTriangles_.count;
        for (const auto& [dropped, noun] :
             {std::pair{&droppedTriangles_, "triangle"}, std::pair{&droppedLines_, "line"}}) {
            if (dropped->count > 0) {
                result_.warnings.push_back(source_ + ": " + dropped->warning(noun));
            }
        }
        if (skippedPrimitives_ > 0) {
            result_.warnings.push_back(source_ + ": skipped " + std::to_string(skippedPrimitives_) +
                                       " primitives of an unknown mode (glTF has 0-6)");
        }
    }

    const tinygltf::Model& model_;
    std::string source_;
    ModelReadResult& result_;
    std::vector<Part> parts_;
    std::uint64_t faces_ = 0;
    // Triangles or lines dropped for an index past their primitive's vertices, and the first.
    struct Dropped {
        std::uint64_t count = 0;
        std::string firstIn;
        std::uint32_t firstIndex = 0;
        std::size_t firstVertexCount = 0;

        void add(const std::string& primitive, std::uint32_t index, std::size_t vertices) {
            if (count++ == 0) {
                firstIn = primitive;
                firstIndex = index;
                firstVertexCount = vertices;
            }
        }
        [[nodiscard]] std::string warning(const std::string& noun) const {
            return "dropped " + std::to_string(count) + " " + noun + (count == 1 ? "" : "s") +
                   " referencing a vertex out of range; the first is in " + firstIn +
                   " with vertex index " + std::to_string(firstIndex) + " (it has " +
                   std::to_string(firstVertexCount) + " vertices)";
        }
    };
    Dropped droppedTriangles_;
    Dropped droppedLines_;
    std::uint64_t skippedPrimitives_ = 0;
    bool vertexColours_ = false;       // some primitive has COLOR_0
    std::map<int, int> textureSlots_;  // glTF texture index to result_.textures index
};

// tinygltf's image callback: the bytes are kept as they are in the file (PNG, JPEG), for the
// images a material shows to be decoded when a frame first shows them; decoding all of them
// here took 0.6 s and 114 MB for a model (DamagedHelmet) of five 2048 x 2048 maps, four of
// which igstudio never shows.
bool keepEncodedImage(tinygltf::Image* image, int /*index*/, std::string* /*error*/,
                      std::string* /*warning*/, int /*width*/, int /*height*/,
                      const unsigned char* bytes, int size, void* /*user*/) {
    image->image.assign(bytes, bytes + size);
    return true;
}

// The bytes of the other files a .gltf names (buffers and images not in data: URIs).
std::uint64_t externalBytes(const tinygltf::Model& model) {
    std::uint64_t total = 0;
    for (const tinygltf::Buffer& buffer : model.buffers) {
        if (!buffer.uri.empty() && buffer.uri.rfind("data:", 0) != 0) {
            total += buffer.data.size();
        }
    }
    for (const tinygltf::Image& image : model.images) {
        total += image.uri.empty() ? 0 : image.image.size();
    }
    return total;
}

std::uint32_t read32(std::span<const char> bytes, std::size_t at) {
    std::uint32_t value = 0;
    for (int b = 3; b >= 0; --b) {
        value = (value << 8U) | static_cast<std::uint8_t>(bytes[at + static_cast<std::size_t>(b)]);
    }
    return value;
}

// The lengths of a GLB's header and chunks against each other and the file, each error naming
// the length that is wrong and where it is.
void checkGlbLayout(std::span<const char> bytes, const std::string& source) {
    const auto failGlb = [&](const std::string& message) {
        throw LoadError(source + ": GLB: " + message);
    };
    const std::uint64_t size = bytes.size();
    if (size < 20) {
        failGlb("the file is " + std::to_string(size) +
                " bytes, shorter than the 12-byte header and a chunk header");
    }
    const std::uint64_t length = read32(bytes, 8);
    if (length != size) {
        failGlb("the header's length (bytes 8-11) is " + std::to_string(length) +
                " bytes, but the file is " + std::to_string(size));
    }
    const std::uint64_t jsonLength = read32(bytes, 12);
    if (std::memcmp(bytes.data() + 16, "JSON", 4) != 0) {
        failGlb("the first chunk (bytes 16-19) is not the JSON chunk");
    }
    if (20 + jsonLength > length) {
        failGlb("the JSON chunk's length (bytes 12-15) is " + std::to_string(jsonLength) +
                " bytes, past the end of the " + std::to_string(length) + "-byte file");
    }
    const std::uint64_t binAt = 20 + jsonLength;
    if (binAt + 8 <= length) {
        const std::uint64_t binLength = read32(bytes, binAt);
        if (binAt + 8 + binLength > length) {
            failGlb("the second chunk's length (bytes " + std::to_string(binAt) + "-" +
                    std::to_string(binAt + 3) + ") is " + std::to_string(binLength) +
                    " bytes, past the end of the " + std::to_string(length) + "-byte file");
        }
    }
}

// glTF says a reader must refuse a file whose required extensions it does not implement;
// igstudio implements none.
void refuseRequiredExtensions(const tinygltf::Model& model, const std::string& source) {
    if (model.extensionsRequired.empty()) {
        return;
    }
    std::string names;
    for (const std::string& name : model.extensionsRequired) {
        names += (names.empty() ? "" : ", ") + name;
    }
    throw LoadError(source + ": extensionsRequired: " + names +
                    (model.extensionsRequired.size() == 1 ? " is" : " are") +
                    " not supported (igstudio reads core glTF 2.0)");
}

}  // namespace

bool isGlb(std::span<const char> bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

ModelReadResult readGltf(std::span<const char> bytes, const std::string& source) {
    if (bytes.size() > 0xFFFFFFFFULL) {
        throw LoadError(source + ": larger than the 4 GB a glTF file can be");
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, nullptr);
    tinygltf::Model model;
    std::string error;
    std::string warning;
    const std::filesystem::path folder = std::filesystem::path(source).parent_path();
    const std::string baseDir = folder.empty() ? std::string(".") : folder.string();
    const bool binary = isGlb(bytes);
    if (binary) {
        checkGlbLayout(bytes, source);
    }
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), baseDir)
               : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                            static_cast<unsigned int>(bytes.size()), baseDir);
    // Read before tinygltf's own checks fail on what an extension changes (a Draco mesh's
    // accessors have no buffer views).
    refuseRequiredExtensions(model, source);
    if (!ok) {
        const GltfJson json{binary ? bytes.subspan(20, read32(bytes, 12)) : bytes, binary};
        // tinygltf keeps the buffers it read: the next one is the one it failed on.
        throw LoadError(gltfFailure(json, baseDir, source, error, model.buffers.size()));
    }
    ModelReadResult result;
    result.format = ModelFormat::Gltf;
    result.binary = binary;
    if (!warning.empty()) {
        result.warnings.push_back(gltfWarning(warning, baseDir, source));
    }
    result.externalBytes = externalBytes(model);
    GltfFlattener(model, source, result).flatten();
    return result;
}

}  // namespace igstudio
