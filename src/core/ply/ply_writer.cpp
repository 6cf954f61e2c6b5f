#include "core/ply/ply_writer.hpp"

#include <bit>
#include <charconv>
#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include "core/atomic_file.hpp"

namespace igstudio {
namespace {

// Collects output in a buffer that is either the result or flushed to a file when full.
class ByteSink {
  public:
    explicit ByteSink(AtomicFileWriter* file = nullptr) : file_(file) {}

    void append(const char* data, std::size_t size) {
        buffer_.append(data, size);
        if (file_ != nullptr && buffer_.size() >= kFlushAt) {
            flush();
        }
    }
    void append(std::string_view text) { append(text.data(), text.size()); }

    void flush() {
        if (file_ != nullptr && !buffer_.empty()) {
            file_->write(buffer_.data(), buffer_.size());
            buffer_.clear();
        }
    }

    std::string take() { return std::move(buffer_); }

  private:
    static constexpr std::size_t kFlushAt = std::size_t{1} << 20;
    AtomicFileWriter* file_;
    std::string buffer_;
};

std::string headerText(const Mesh& mesh, PlyFormat format) {
    std::string text = "ply\nformat " + formatName(format) + " 1.0\ncomment written by igstudio\n";
    text += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
    text += "property float x\nproperty float y\nproperty float z\n";
    if (mesh.hasNormals()) {
        text += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    if (mesh.hasColors()) {
        text += "property float red\nproperty float green\nproperty float blue\n";
        text += "property float alpha\n";
    }
    if (mesh.hasTexcoords()) {
        text += "property float u\nproperty float v\n";
    }
    text += "element face " + std::to_string(mesh.triangles.size()) + "\n";
    text += "property list uchar uint vertex_indices\nend_header\n";
    return text;
}

class AsciiWriter {
  public:
    explicit AsciiWriter(ByteSink& sink) : sink_(sink) {}

    void value(float number) {
        separate();
        char text[32];
        const auto result = std::to_chars(text, text + sizeof(text), number);
        sink_.append(text, static_cast<std::size_t>(result.ptr - text));
    }
    void value(std::uint32_t number) {
        separate();
        char text[16];
        const auto result = std::to_chars(text, text + sizeof(text), number);
        sink_.append(text, static_cast<std::size_t>(result.ptr - text));
    }
    void endLine() {
        sink_.append("\n", 1);
        first_ = true;
    }

  private:
    void separate() {
        if (!first_) {
            sink_.append(" ", 1);
        }
        first_ = false;
    }
    ByteSink& sink_;
    bool first_ = true;
};

template <bool Swap>
class BinaryWriter {
  public:
    explicit BinaryWriter(ByteSink& sink) : sink_(sink) {}

    void value(float number) { value(std::bit_cast<std::uint32_t>(number)); }
    void value(std::uint32_t number) {
        if constexpr (Swap) {
            number = __builtin_bswap32(number);
        }
        sink_.append(reinterpret_cast<const char*>(&number), sizeof(number));
    }
    void count(std::uint8_t number) { sink_.append(reinterpret_cast<const char*>(&number), 1); }
    void endLine() {}

  private:
    ByteSink& sink_;
};

template <class Writer>
void writeBody(const Mesh& mesh, Writer& writer) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            writer.value(mesh.positions[i][c]);
        }
        if (mesh.hasNormals()) {
            for (int c = 0; c < 3; ++c) {
                writer.value(mesh.normals[i][c]);
            }
        }
        if (mesh.hasColors()) {
            for (int c = 0; c < 4; ++c) {
                writer.value(mesh.colors[i][c]);
            }
        }
        if (mesh.hasTexcoords()) {
            writer.value(mesh.texcoords[i].x);
            writer.value(mesh.texcoords[i].y);
        }
        writer.endLine();
    }
    for (const glm::uvec3& triangle : mesh.triangles) {
        if constexpr (std::is_same_v<Writer, AsciiWriter>) {
            writer.value(std::uint32_t{3});
        } else {
            writer.count(3);
        }
        writer.value(triangle.x);
        writer.value(triangle.y);
        writer.value(triangle.z);
        writer.endLine();
    }
}

void writeMesh(const Mesh& mesh, PlyFormat format, ByteSink& sink) {
    const std::string problem = describeInvalidMesh(mesh);
    if (!problem.empty()) {
        throw std::invalid_argument("cannot write an invalid mesh: " + problem);
    }
    sink.append(headerText(mesh, format));
    const bool bigHost = std::endian::native == std::endian::big;
    if (format == PlyFormat::Ascii) {
        AsciiWriter writer(sink);
        writeBody(mesh, writer);
    } else if ((format == PlyFormat::BinaryBigEndian) != bigHost) {
        BinaryWriter<true> writer(sink);
        writeBody(mesh, writer);
    } else {
        BinaryWriter<false> writer(sink);
        writeBody(mesh, writer);
    }
}

}  // namespace

std::string writePlyToString(const Mesh& mesh, PlyFormat format) {
    ByteSink sink;
    writeMesh(mesh, format, sink);
    return sink.take();
}

void writePly(const Mesh& mesh, const std::filesystem::path& file, PlyFormat format) {
    AtomicFileWriter writer(file);
    ByteSink sink(&writer);
    writeMesh(mesh, format, sink);
    sink.flush();
    writer.commit();
}

}  // namespace igstudio
