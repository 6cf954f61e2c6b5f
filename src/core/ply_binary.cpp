#include "core/ply_binary.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core/load_error.hpp"
#include "core/ply_binary_values.hpp"
#include "core/ply_block_fetcher.hpp"
#include "core/ply_memory.hpp"
#include "core/ply_parallel.hpp"

namespace igstudio {
namespace {

std::optional<std::size_t> fixedStride(const PlyElement& element) {
    std::size_t stride = 0;
    for (const PlyProperty& property : element.properties) {
        if (property.isList) {
            return std::nullopt;
        }
        stride += scalarSize(property.type);
    }
    return stride;
}

struct VertexField {
    std::size_t offset;
    PlyScalarType type;
    VertexRole role;
    float divisor;
    std::size_t property;
};

template <bool Swap>
class BinaryReader {
  public:
    BinaryReader(const PlyBodyContext& context, TriangleSink& sink)
        : context_(context),
          data_(context.bytes.data()),
          size_(context.bytes.size()),
          position_(context.header.dataOffset),
          sink_(sink),
          pages_(data_ + position_, context.releaseReadPages),
          fetcher_(context.bytes, context.fileDescriptor, context.source) {}

    // Reads the whole body; or, given the byte range of the face element, all but the faces.
    void read(std::optional<std::pair<std::size_t, std::size_t>> facesToJump = std::nullopt) {
        const std::vector<PlyElement>& elements = context_.header.elements;
        const std::size_t count =
            context_.verticesOnly ? context_.layout.vertexElement + 1 : elements.size();
        for (element_ = 0; element_ < count; ++element_) {
            instance_ = 0;
            if (element_ == context_.layout.vertexElement) {
                readVertices();
            } else if (element_ == context_.layout.faceElement) {
                if (facesToJump) {
                    position_ = facesToJump->second;
                } else {
                    readFaces();
                }
            } else {
                skipElement();
            }
        }
        if (!context_.verticesOnly && position_ != size_) {
            element_ = elements.size();
            fail(position_, std::to_string(size_ - position_) +
                                " bytes of trailing data after the last element");
        }
    }

    // Faces known to fill [begin, begin + 13 * count) exactly; false as soon as one of them is
    // not a triangle, and then only a sequential read can tell where each face starts. Tells
    // `filledBytes` how far into the triangle array it has written.
    bool readPackedTriangles(std::size_t begin, std::atomic<std::size_t>& filledBytes) {
        element_ = context_.layout.faceElement;
        position_ = begin;
        const std::uint64_t count = element().count;
        for (instance_ = 0; instance_ < count;) {
            const auto inBlock =
                static_cast<std::size_t>(std::min<std::uint64_t>(kBlockFaces, count - instance_));
            const char* block = fetcher_.fetch(position_, inBlock * 13);
            for (std::size_t i = 0; i < inBlock; ++i, ++instance_) {
                const char* p = block + i * 13;
                if (*p != 3) {
                    return false;
                }
                sink_.addTriangle(instance_, load<std::uint32_t, Swap>(p + 1),
                                  load<std::uint32_t, Swap>(p + 5),
                                  load<std::uint32_t, Swap>(p + 9));
            }
            position_ += inBlock * 13;
            filledBytes.store(sink_.written() * sizeof(glm::uvec3), std::memory_order_relaxed);
        }
        return true;
    }

  private:
    // About 64 KB per fetch: big enough that a read's fixed cost vanishes, small enough to
    // stay in the core's cache while it is parsed.
    static constexpr std::size_t kBlockBytes = std::size_t{1} << 16;
    static constexpr std::size_t kBlockFaces = kBlockBytes / 16;

    [[nodiscard]] const PlyElement& element() const { return context_.header.elements[element_]; }

    [[noreturn]] void fail(std::size_t at, const std::string& what) const {
        std::string where = context_.source + ": byte " + std::to_string(at) + ": ";
        if (element_ < context_.header.elements.size()) {
            where += element().name + " " + std::to_string(instance_) + ": ";
        }
        throw LoadError(where + what);
    }

    void need(std::size_t bytes, const std::string& what) const {
        if (size_ - position_ < bytes) {
            fail(position_, "unexpected end of file in " + what + " (" + std::to_string(bytes) +
                                " bytes needed, " + std::to_string(size_ - position_) + " left)");
        }
    }

    // All instances of a list-free element at once, or the one that the file cuts short.
    void needFixed(std::size_t stride) {
        const std::uint64_t count = element().count;
        const std::size_t left = size_ - position_;
        if (stride > 0 && count > left / stride) {
            instance_ = left / stride;
            position_ += static_cast<std::size_t>(instance_) * stride;
            need(stride, "element " + element().name);
        }
    }

    std::uint64_t readCount(const PlyProperty& list) {
        need(scalarSize(list.countType), "the count of list " + list.name);
        const std::int64_t count = loadInteger<Swap>(data_ + position_, list.countType);
        if (count < 0) {
            fail(position_,
                 "negative list count " + std::to_string(count) + " (property " + list.name + ")");
        }
        const auto items = static_cast<std::uint64_t>(count);
        position_ += scalarSize(list.countType);
        const std::size_t itemSize = scalarSize(list.type);
        if (items > (size_ - position_) / itemSize) {
            fail(position_, "list count " + std::to_string(items) +
                                " runs past the end of the file (property " + list.name + ": " +
                                std::to_string(items * itemSize) + " bytes needed, " +
                                std::to_string(size_ - position_) + " left)");
        }
        return items;
    }

    void skipProperty(const PlyProperty& property) {
        if (property.isList) {
            const std::uint64_t items = readCount(property);
            position_ += static_cast<std::size_t>(items) * scalarSize(property.type);
        } else {
            need(scalarSize(property.type), "property " + property.name);
            position_ += scalarSize(property.type);
        }
    }

    void skipElement() {
        if (const std::optional<std::size_t> stride = fixedStride(element())) {
            needFixed(*stride);
            position_ += static_cast<std::size_t>(element().count) * *stride;
            return;
        }
        for (instance_ = 0; instance_ < element().count; ++instance_) {
            for (const PlyProperty& property : element().properties) {
                skipProperty(property);
            }
        }
    }

    std::vector<VertexField> keptFields() const {
        std::vector<VertexField> fields;
        std::size_t offset = 0;
        for (std::size_t i = 0; i < element().properties.size(); ++i) {
            const PlyProperty& property = element().properties[i];
            const VertexRole role = context_.layout.vertexRoles[i];
            if (role != VertexRole::Skip) {
                fields.push_back(
                    {offset, property.type, role, context_.layout.vertexDivisors[i], i});
            }
            offset += property.isList ? 0 : scalarSize(property.type);
        }
        return fields;
    }

    // The field's bytes at `p`, which are the file's bytes at offset `at`.
    void store(const VertexField& field, const char* p, std::size_t at) {
        const float value = loadAsFloat<Swap>(p, field.type) / field.divisor;
        if (!std::isfinite(value)) {
            fail(at, "property " + element().properties[field.property].name +
                         " is not a finite number");
        }
        context_.target.store(field.role, static_cast<std::size_t>(instance_), value);
    }

    void readVertices() {
        const std::optional<std::size_t> stride = fixedStride(element());
        if (!stride) {
            sizeVertexArrays(context_);
            readVerticesWithLists();
            return;
        }
        needFixed(*stride);
        const std::uint64_t count = element().count;
        const std::vector<VertexField> fields = keptFields();
        const bool packedXyz =
            !Swap && *stride == 12 && fields.size() == 3 && fields[0].role == VertexRole::X &&
            fields[0].offset == 0 && fields[1].role == VertexRole::Y && fields[1].offset == 4 &&
            fields[2].role == VertexRole::Z && fields[2].offset == 8 &&
            fields[0].type == PlyScalarType::Float32 && fields[1].type == PlyScalarType::Float32 &&
            fields[2].type == PlyScalarType::Float32;
        if (packedXyz) {
            readPackedXyz(count);
            return;
        }
        sizeVertexArrays(context_);
        // At least one vertex per block, however wide a vertex is (x, y and z make the stride
        // at least 3 bytes; the inner max() only spares the division a zero).
        const std::size_t perBlock =
            std::max<std::size_t>(1, kBlockBytes / std::max<std::size_t>(*stride, 1));
        for (std::uint64_t first = 0; first < count; first += perBlock) {
            const auto inBlock =
                static_cast<std::size_t>(std::min<std::uint64_t>(perBlock, count - first));
            const std::size_t blockOffset = position_ + static_cast<std::size_t>(first) * *stride;
            const char* block = fetcher_.fetch(blockOffset, inBlock * *stride);
            for (std::size_t i = 0; i < inBlock; ++i) {
                instance_ = first + i;
                for (const VertexField& field : fields) {
                    const std::size_t at = i * *stride + field.offset;
                    store(field, block + at, blockOffset + at);
                }
            }
        }
        position_ += static_cast<std::size_t>(count) * *stride;
    }

    // The layout of nearly every binary PLY: the file's bytes are the array's bytes, checked
    // and appended block by block, so that each output byte is written once while in cache.
    void readPackedXyz(std::uint64_t count) {
        std::vector<glm::vec3>& positions = context_.mesh.positions;
        positions.clear();
        const auto vertices = static_cast<std::size_t>(count);
        constexpr std::size_t kBlockVertices = kBlockBytes / 12;
        for (std::size_t first = 0; first < vertices; first += kBlockVertices) {
            const std::size_t inBlock = std::min(kBlockVertices, vertices - first);
            const std::size_t blockOffset = position_ + first * 12;
            const char* block = fetcher_.fetch(blockOffset, inBlock * 12);
            // Exponent all ones is NaN or infinity; one branch-free pass until something is.
            bool bad = false;
            for (std::size_t i = 0; i < inBlock * 3; ++i) {
                bad |= (load<std::uint32_t, false>(block + i * 4) & 0x7f800000U) == 0x7f800000U;
            }
            if (bad) {
                std::size_t i = 0;
                while ((load<std::uint32_t, false>(block + i * 4) & 0x7f800000U) != 0x7f800000U) {
                    ++i;
                }
                instance_ = first + i / 3;
                fail(blockOffset + i * 4,
                     std::string("property ") + "xyz"[i % 3] + " is not a finite number");
            }
            positions.resize(first + inBlock);
            std::memcpy(positions.data() + first, block, inBlock * 12);
        }
        position_ += vertices * 12;
    }

    void readVerticesWithLists() {
        const std::vector<VertexRole>& roles = context_.layout.vertexRoles;
        for (instance_ = 0; instance_ < element().count; ++instance_) {
            if (instance_ >= context_.target.vertexCapacity) {
                fail(position_, "more vertices than the file's size allows");
            }
            for (std::size_t i = 0; i < element().properties.size(); ++i) {
                const PlyProperty& property = element().properties[i];
                if (roles[i] == VertexRole::Skip) {
                    skipProperty(property);
                    continue;
                }
                need(scalarSize(property.type), "property " + property.name);
                store({0, property.type, roles[i], context_.layout.vertexDivisors[i], i},
                      data_ + position_, position_);
                position_ += scalarSize(property.type);
            }
        }
    }

    void readFaces() {
        const std::vector<PlyProperty>& properties = element().properties;
        const PlyProperty& indices = properties[context_.layout.faceIndexProperty];
        const bool fastTriangles = properties.size() == 1 && scalarSize(indices.countType) == 1 &&
                                   scalarSize(indices.type) == 4;
        const std::uint64_t count = element().count;
        for (instance_ = 0; instance_ < count; ++instance_) {
            pages_.consumedUpTo(data_ + position_);
            if (fastTriangles && size_ - position_ >= 13 && data_[position_] == 3) {
                const char* p = data_ + position_ + 1;
                sink_.addTriangle(instance_, load<std::uint32_t, Swap>(p),
                                  load<std::uint32_t, Swap>(p + 4),
                                  load<std::uint32_t, Swap>(p + 8));
                position_ += 13;
                continue;
            }
            readFace();
        }
    }

    void readFace() {
        const std::vector<PlyProperty>& properties = element().properties;
        for (std::size_t i = 0; i < properties.size(); ++i) {
            if (i != context_.layout.faceIndexProperty) {
                skipProperty(properties[i]);
                continue;
            }
            const PlyProperty& list = properties[i];
            const std::uint64_t items = readCount(list);
            const std::size_t itemSize = scalarSize(list.type);
            polygon_.clear();
            for (std::uint64_t k = 0; k < items; ++k) {
                polygon_.push_back(loadInteger<Swap>(data_ + position_, list.type));
                position_ += itemSize;
            }
            sink_.addPolygon(instance_, polygon_);
        }
    }

    const PlyBodyContext& context_;
    const char* data_;
    std::size_t size_;
    std::size_t position_;
    TriangleSink& sink_;
    ConsumedPages pages_;
    BlockFetcher fetcher_;
    std::size_t element_ = 0;
    std::uint64_t instance_ = 0;
    std::vector<std::int64_t> polygon_;
};

// The byte range of the face element when the faces can be read apart from the rest: every
// other element has a fixed size, faces are uchar-counted 32-bit indices, and the bytes left
// for them are exactly 13 per face, as they are when all of them are triangles.
std::optional<std::pair<std::size_t, std::size_t>> separableFaces(const PlyBodyContext& context) {
    const std::size_t face = context.layout.faceElement;
    if (face == kNoIndex || context.verticesOnly) {
        return std::nullopt;
    }
    const PlyElement& faces = context.header.elements[face];
    if (faces.properties.size() != 1 || scalarSize(faces.properties[0].countType) != 1 ||
        scalarSize(faces.properties[0].type) != 4) {
        return std::nullopt;
    }
    const std::size_t size = context.bytes.size() - context.header.dataOffset;
    std::size_t before = 0;
    std::size_t others = 0;
    for (std::size_t i = 0; i < context.header.elements.size(); ++i) {
        if (i == face) {
            before = others;
            continue;
        }
        const PlyElement& element = context.header.elements[i];
        const std::optional<std::size_t> stride = fixedStride(element);
        if (!stride || (*stride > 0 && element.count > (size - others) / *stride)) {
            return std::nullopt;
        }
        others += static_cast<std::size_t>(element.count) * *stride;
    }
    if (faces.count > (size - others) / 13 || (size - others) != faces.count * 13) {
        return std::nullopt;
    }
    const std::size_t begin = context.header.dataOffset + before;
    return std::make_pair(begin, begin + static_cast<std::size_t>(faces.count) * 13);
}

template <bool Swap>
FaceDropStats readBody(const PlyBodyContext& context, const PlyThreading& threading) {
    const std::uint32_t vertexCount = context.layout.vertexCount;
    const auto faces = separableFaces(context);
    const unsigned threads =
        threading.threads > 0 ? threading.threads : std::thread::hardware_concurrency();
    if (faces && threads > 1 && faces->second - faces->first >= threading.minBytesPerThread) {
        // The face job appends, so its 12 bytes per face are written once, not zeroed first.
        // The first touch of fresh memory is a large part of the whole load: each job pays
        // for the arrays it fills, and the vertex job, which has less to do, then faults in
        // the far end of the triangle array before the face job gets there.
        std::optional<TriangleSink> faceSink;
        bool trianglesOnly = false;
        std::exception_ptr error;
        std::exception_ptr unreadable;
        std::atomic<std::size_t> filledBytes{0};
        const glm::uvec3* triangles = context.mesh.triangles.data();
        runInParallel(2, [&](std::size_t job) {
            try {
                if (job == 0) {
                    TriangleSink unused({}, 0, vertexCount, true);
                    BinaryReader<Swap>(context, unused).read(faces);
                    prefaultFromTheEnd(triangles, triangles + context.triangleSlots, filledBytes);
                } else {
                    faceSink.emplace(context.mesh.triangles, vertexCount);
                    trianglesOnly = BinaryReader<Swap>(context, *faceSink)
                                        .readPackedTriangles(faces->first, filledBytes);
                }
            } catch (...) {
                // The face job only throws when the file can no longer be read (it changed
                // since it was opened), and then the sequential read must not try: it would
                // fault on the mapping. The vertex job's errors are for the sequential read to
                // place, as it always does.
                (job == 0 ? error : unreadable) = std::current_exception();
            }
        });
        if (unreadable) {
            std::rethrow_exception(unreadable);
        }
        if (!error && trianglesOnly) {
            return faceSink->stats();
        }
        context.mesh.triangles.clear();
        // Polygons or a malformed file: the sequential read finds where, as it always does.
    }
    sizeTriangles(context);
    TriangleSink sink(context.mesh.triangles, 0, vertexCount, true);
    BinaryReader<Swap>(context, sink).read();
    if (context.layout.faceElement != kNoIndex) {
        assembleTriangles(context.mesh.triangles, std::span<const TriangleSink>(&sink, 1));
    }
    return sink.stats();
}

}  // namespace

FaceDropStats readBinaryBody(const PlyBodyContext& context, const PlyThreading& threading) {
    const bool fileIsBig = context.header.format == PlyFormat::BinaryBigEndian;
    const bool swap = fileIsBig != (std::endian::native == std::endian::big);
    return swap ? readBody<true>(context, threading) : readBody<false>(context, threading);
}

}  // namespace igstudio
