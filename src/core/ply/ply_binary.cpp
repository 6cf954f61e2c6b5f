#include "core/ply/ply_binary.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <utility>

#include "core/load_error.hpp"
#include "core/ply/ply_binary_values.hpp"
#include "core/ply/ply_block_fetcher.hpp"
#include "core/ply/ply_memory.hpp"
#include "core/ply/ply_parallel.hpp"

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
          size_(context.bytes.size()),
          position_(context.header.dataOffset),
          sink_(sink),
          fetcher_(context.bytes, context.fileDescriptor, context.source) {}

    // Reads the whole body; or, given the byte range of the face element, all but the faces.
    void read(std::optional<std::pair<std::size_t, std::size_t>> facesToJump = std::nullopt) {
        const std::size_t count = context_.verticesOnly ? context_.layout.vertexElement + 1
                                                        : context_.header.elements.size();
        readElements(0, count, context_.header.dataOffset, facesToJump);
    }

    // Reads the elements before `element`, which start the body.
    void readBefore(std::size_t element) {
        readElements(0, element, context_.header.dataOffset, std::nullopt);
    }

    // Reads `element` and all after it, `element` starting at byte `begin`, and notes where
    // any bytes after them start. Tells `filledBytes`, if given, how far into the triangle
    // array it has written.
    void readFrom(std::size_t element, std::size_t begin,
                  std::atomic<std::size_t>* filledBytes = nullptr) {
        filledBytes_ = filledBytes;
        readElements(element, context_.header.elements.size(), begin, std::nullopt);
    }

    // Faces known to fill [begin, begin + 13 * count) exactly; false as soon as one of them is
    // not a triangle, and then only a sequential read can tell where each face starts. Tells
    // `filledBytes` how far into the triangle array it has written.
    bool readPackedTriangles(std::size_t begin, std::atomic<std::size_t>& filledBytes) {
        element_ = context_.layout.faceElement;
        position_ = begin;
        const std::uint64_t count = element().count;
        const bool signedIndices = element().properties[0].type == PlyScalarType::Int32;
        for (instance_ = 0; instance_ < count;) {
            const auto inBlock =
                static_cast<std::size_t>(std::min<std::uint64_t>(kBlockFaces, count - instance_));
            const char* block = bytesAt(position_, inBlock * 13);
            for (std::size_t i = 0; i < inBlock; ++i, ++instance_) {
                const char* p = block + i * 13;
                if (*p != 3) {
                    return false;
                }
                sink_.addTriangle(instance_, load<std::uint32_t, Swap>(p + 1),
                                  load<std::uint32_t, Swap>(p + 5),
                                  load<std::uint32_t, Swap>(p + 9), signedIndices);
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

    void readElements(std::size_t first, std::size_t last, std::size_t begin,
                      std::optional<std::pair<std::size_t, std::size_t>> facesToJump) {
        const std::vector<PlyElement>& elements = context_.header.elements;
        position_ = begin;
        for (element_ = first; element_ < last; ++element_) {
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
        // What follows the last element is not the model's: never read, only reported.
        if (last == elements.size() && position_ != size_ && context_.trailing != nullptr) {
            *context_.trailing = PlyTrailingBytes{position_, 0};
        }
    }

    // The file's bytes [offset, offset + length), which the caller has checked are in the
    // file: from the block fetched last when it holds them, else from a new block that starts
    // at `offset`. Valid until the next call.
    const char* bytesAt(std::size_t offset, std::size_t length) {
        if (offset < windowBegin_ || offset > windowEnd_ || length > windowEnd_ - offset) {
            const std::size_t fetched = std::min(std::max(length, kBlockBytes), size_ - offset);
            window_ = fetcher_.fetch(offset, fetched);
            windowBegin_ = offset;
            windowEnd_ = offset + fetched;
        }
        return window_ + (offset - windowBegin_);
    }

    [[nodiscard]] const PlyElement& element() const { return context_.header.elements[element_]; }

    [[noreturn]] void fail(std::size_t at, const std::string& what) const {
        std::string where = context_.source + ": byte " + std::to_string(at) + ": ";
        if (element_ < context_.header.elements.size()) {
            where += element().name + " " + std::to_string(instance_) + ": ";
        }
        throw LoadError(where + what);
    }

    // `what` and `name` make the message, built only when it is needed: this runs per value.
    void need(std::size_t bytes, const char* what, const std::string& name) const {
        if (size_ - position_ < bytes) {
            fail(position_, std::string("unexpected end of file in ") + what + name + " (" +
                                std::to_string(bytes) + " bytes needed, " +
                                std::to_string(size_ - position_) + " left)");
        }
    }

    // All instances of a list-free element at once, or the one that the file cuts short.
    void needFixed(std::size_t stride) {
        const std::uint64_t count = element().count;
        const std::size_t left = size_ - position_;
        if (stride > 0 && count > left / stride) {
            instance_ = left / stride;
            position_ += static_cast<std::size_t>(instance_) * stride;
            need(stride, "element ", element().name);
        }
    }

    std::uint64_t readCount(const PlyProperty& list) {
        need(scalarSize(list.countType), "the count of list ", list.name);
        const std::int64_t count =
            loadInteger<Swap>(bytesAt(position_, scalarSize(list.countType)), list.countType);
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
            need(scalarSize(property.type), "property ", property.name);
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
            const char* block = bytesAt(blockOffset, inBlock * *stride);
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
            const char* block = bytesAt(blockOffset, inBlock * 12);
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
                need(scalarSize(property.type), "property ", property.name);
                store({0, property.type, roles[i], context_.layout.vertexDivisors[i], i},
                      bytesAt(position_, scalarSize(property.type)), position_);
                position_ += scalarSize(property.type);
            }
        }
    }

    void readFaces() {
        const std::vector<PlyProperty>& properties = element().properties;
        const PlyProperty& indices = properties[context_.layout.faceIndexProperty];
        // The layout of nearly every file: only a uchar-counted list of 32-bit indices.
        const bool fastLists = properties.size() == 1 && scalarSize(indices.countType) == 1 &&
                               scalarSize(indices.type) == 4 && !context_.layout.faceStrips;
        const bool signedIndices = indices.type == PlyScalarType::Int32;
        const std::uint64_t count = element().count;
        std::array<std::int64_t, 255> corners{};
        for (instance_ = 0; instance_ < count; ++instance_) {
            if (filledBytes_ != nullptr && instance_ % kBlockFaces == 0) {
                filledBytes_->store(sink_.written() * sizeof(glm::uvec3),
                                    std::memory_order_relaxed);
            }
            if (!fastLists || position_ == size_) {
                readFace();
                continue;
            }
            const auto cornerCount = static_cast<std::uint8_t>(*bytesAt(position_, 1));
            const std::size_t bytes = 1 + std::size_t{4} * cornerCount;
            if (size_ - position_ < bytes) {
                readFace();  // which says what runs past the end
                continue;
            }
            const char* p = bytesAt(position_, bytes) + 1;
            if (cornerCount == 3) {
                sink_.addTriangle(instance_, load<std::uint32_t, Swap>(p),
                                  load<std::uint32_t, Swap>(p + 4),
                                  load<std::uint32_t, Swap>(p + 8), signedIndices);
            } else {
                for (std::size_t k = 0; k < cornerCount; ++k) {
                    const std::uint32_t index = load<std::uint32_t, Swap>(p + 4 * k);
                    corners[k] = signedIndices ? std::int64_t{static_cast<std::int32_t>(index)}
                                               : std::int64_t{index};
                }
                sink_.addPolygon(instance_,
                                 std::span<const std::int64_t>(corners.data(), cornerCount));
            }
            position_ += bytes;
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
                polygon_.push_back(loadInteger<Swap>(bytesAt(position_, itemSize), list.type));
                position_ += itemSize;
            }
            if (context_.layout.faceStrips) {
                sink_.addStrips(instance_, polygon_, context_.layout.stripRestart);
            } else {
                sink_.addPolygon(instance_, polygon_);
            }
        }
    }

    const PlyBodyContext& context_;
    std::size_t size_;
    std::size_t position_;
    TriangleSink& sink_;
    BlockFetcher fetcher_;
    const char* window_ = nullptr;  // the file's bytes [windowBegin_, windowEnd_)
    std::size_t windowBegin_ = 0;
    std::size_t windowEnd_ = 0;
    std::atomic<std::size_t>* filledBytes_ = nullptr;
    std::size_t element_ = 0;
    std::uint64_t instance_ = 0;
    std::vector<std::int64_t> polygon_;
};

// Where the face element is, when the elements before it all have a fixed size: the byte it
// starts at, and its size too when every other element has a fixed size.
struct FacePlacement {
    std::size_t begin = 0;
    std::optional<std::size_t> bytes;
};

std::optional<FacePlacement> placeFaces(const PlyBodyContext& context) {
    const std::size_t face = context.layout.faceElement;
    if (face == kNoIndex || context.verticesOnly) {
        return std::nullopt;
    }
    const std::size_t size = context.bytes.size() - context.header.dataOffset;
    std::size_t others = 0;
    FacePlacement placement;
    bool allFixed = true;
    for (std::size_t i = 0; i < context.header.elements.size(); ++i) {
        if (i == face) {
            placement.begin = context.header.dataOffset + others;
            continue;
        }
        const PlyElement& element = context.header.elements[i];
        const std::optional<std::size_t> stride = fixedStride(element);
        if (!stride || (*stride > 0 && element.count > (size - others) / *stride)) {
            if (i < face) {
                return std::nullopt;
            }
            allFixed = false;
            break;
        }
        others += static_cast<std::size_t>(element.count) * *stride;
    }
    if (allFixed) {
        placement.bytes = size - others;
    }
    return placement;
}

// The byte range of the face element when its bytes are exactly 13 per face, as they are
// when all of them are triangles of uchar-counted 32-bit indices.
std::optional<std::pair<std::size_t, std::size_t>> packedTriangleRange(
    const PlyBodyContext& context, const std::optional<FacePlacement>& placement) {
    if (!placement || !placement->bytes) {
        return std::nullopt;
    }
    const PlyElement& faces = context.header.elements[context.layout.faceElement];
    if (context.layout.faceStrips || faces.properties.size() != 1 ||
        scalarSize(faces.properties[0].countType) != 1 ||
        scalarSize(faces.properties[0].type) != 4 || faces.count > *placement->bytes / 13 ||
        *placement->bytes != faces.count * 13) {
        return std::nullopt;
    }
    return std::make_pair(placement->begin, placement->begin + *placement->bytes);
}

// How many triangles the faces make when the face element is only its index list and its
// size is known: a face of n >= 3 corners takes (count size) + n * (index size) bytes and
// makes n - 2 triangles, so the size gives the exact total unless some faces have fewer than
// three corners (then more triangles than this). Unknown, or more than 4 per face (whose room
// is left to grow rather than reserved from a count the file could inflate): nullopt.
std::optional<std::size_t> triangleCount(const PlyBodyContext& context,
                                         const std::optional<FacePlacement>& placement) {
    if (!placement || !placement->bytes) {
        return std::nullopt;
    }
    const PlyElement& faces = context.header.elements[context.layout.faceElement];
    if (faces.properties.size() != 1 || !faces.properties[0].isList) {
        return std::nullopt;
    }
    const std::size_t countBytes = scalarSize(faces.properties[0].countType);
    const std::size_t indexBytes = scalarSize(faces.properties[0].type);
    const auto count = static_cast<std::size_t>(faces.count);
    if (count > *placement->bytes / countBytes) {
        return std::nullopt;
    }
    const std::size_t corners = (*placement->bytes - count * countBytes) / indexBytes;
    if (corners < 2 * count || corners - 2 * count > 4 * count) {
        return std::nullopt;
    }
    return corners - 2 * count;
}

// Each job's exception. The vertex job reads bytes before the face job's, so its error is the
// one a sequential read would meet first.
struct JobErrors {
    std::exception_ptr vertices;
    std::exception_ptr faces;
};

// Runs the vertex job on this thread and the face job on another, keeping what they throw.
template <class VertexJob, class FaceJob>
JobErrors runVertexAndFaceJobs(const VertexJob& vertexJob, const FaceJob& faceJob) {
    JobErrors errors;
    runInParallel(2, [&](std::size_t job) {
        try {
            if (job == 0) {
                vertexJob();
            } else {
                faceJob();
            }
        } catch (...) {
            (job == 0 ? errors.vertices : errors.faces) = std::current_exception();
        }
    });
    return errors;
}

template <bool Swap>
FaceDropStats readBody(const PlyBodyContext& context, const PlyThreading& threading) {
    const std::uint32_t vertexCount = context.layout.vertexCount;
    const std::optional<FacePlacement> placement = placeFaces(context);
    const auto packed = packedTriangleRange(context, placement);
    const unsigned threads =
        threading.threads > 0 ? threading.threads : std::thread::hardware_concurrency();
    const bool split = placement && threads > 1 &&
                       context.bytes.size() - placement->begin >= threading.minBytesPerThread;
    if (split && packed) {
        // The face job appends, so its 12 bytes per face are written once, not zeroed first.
        // The first touch of fresh memory is a large part of the whole load: each job pays
        // for the arrays it fills, and the vertex job, which has less to do, then faults in
        // the far end of the triangle array before the face job gets there.
        std::optional<TriangleSink> faceSink;
        bool trianglesOnly = false;
        std::atomic<std::size_t> filledBytes{0};
        const glm::uvec3* triangles = context.mesh.triangles.data();
        const JobErrors errors = runVertexAndFaceJobs(
            [&] {
                TriangleSink unused({}, 0, vertexCount, true);
                BinaryReader<Swap>(context, unused).read(packed);
                prefaultFromTheEnd(triangles, triangles + context.triangleSlots, filledBytes);
            },
            [&] {
                faceSink.emplace(context.mesh.triangles, vertexCount, context.indexBase);
                trianglesOnly = BinaryReader<Swap>(context, *faceSink)
                                    .readPackedTriangles(packed->first, filledBytes);
            });
        // The face job only throws when the file can no longer be read (it changed since it
        // was opened); the vertex job's errors are for the read below to place, as it
        // always does.
        if (errors.faces) {
            std::rethrow_exception(errors.faces);
        }
        if (!errors.vertices && trianglesOnly) {
            return faceSink->takeStats();
        }
        context.mesh.triangles.clear();
        // Polygons, or a malformed file: read again below.
    }
    // Room for every triangle when the faces' size tells how many there are, so that the
    // triangles are appended without the array ever moving.
    const std::optional<std::size_t> triangles = triangleCount(context, placement);
    if (triangles && *triangles > context.mesh.triangles.capacity()) {
        reserveWithHugePages(context.mesh.triangles, *triangles);
    }
    TriangleSink faceSink(context.mesh.triangles, vertexCount, context.indexBase);
    if (split) {
        // Faces of any kind from where they start, on their own thread, while this one reads
        // the elements before them.
        std::atomic<std::size_t> filledBytes{0};
        const glm::uvec3* storage = context.mesh.triangles.data();
        const JobErrors errors = runVertexAndFaceJobs(
            [&] {
                TriangleSink unused({}, 0, vertexCount, true);
                BinaryReader<Swap>(context, unused).readBefore(context.layout.faceElement);
                if (triangles) {
                    prefaultFromTheEnd(storage, storage + *triangles, filledBytes);
                }
            },
            [&] {
                BinaryReader<Swap>(context, faceSink)
                    .readFrom(context.layout.faceElement, placement->begin, &filledBytes);
            });
        for (const std::exception_ptr& error : {errors.vertices, errors.faces}) {
            if (error) {
                std::rethrow_exception(error);
            }
        }
        return faceSink.takeStats();
    }
    BinaryReader<Swap>(context, faceSink).read();
    return faceSink.takeStats();
}

}  // namespace

FaceDropStats readBinaryBody(const PlyBodyContext& context, const PlyThreading& threading) {
    const bool fileIsBig = context.header.format == PlyFormat::BinaryBigEndian;
    const bool swap = fileIsBig != (std::endian::native == std::endian::big);
    return swap ? readBody<true>(context, threading) : readBody<false>(context, threading);
}

}  // namespace igstudio
