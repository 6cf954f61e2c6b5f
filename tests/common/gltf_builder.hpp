#pragma once

// Small glTF 2.0 files written by tests: one buffer (a base64 data: URI in a .gltf, the BIN
// chunk of a .glb), accessors added one by one, and the rest of the JSON given as text.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace igstudio::testing {

class GltfBuilder {
  public:
    // Adds a tightly packed buffer view and an accessor over it; returns the accessor's index.
    int floats(const std::vector<float>& values, const char* type) {
        return add(values.data(), values.size() * 4, 5126, countOf(values.size(), type), type);
    }
    int indices16(const std::vector<std::uint16_t>& values) {
        return add(values.data(), values.size() * 2, 5123, values.size(), "SCALAR");
    }
    int indices32(const std::vector<std::uint32_t>& values) {
        return add(values.data(), values.size() * 4, 5125, values.size(), "SCALAR");
    }
    // Raw bytes in a buffer view of their own (an image, a sparse accessor's parts); returns
    // the view's index.
    int view(const void* data, std::size_t size) {
        const std::size_t offset = bin_.size();
        bin_.append(static_cast<const char*>(data), size);
        while (bin_.size() % 4 != 0) {
            bin_ += '\0';
        }
        views_.push_back(R"({"buffer":0,"byteOffset":)" + std::to_string(offset) +
                         R"(,"byteLength":)" + std::to_string(size) + "}");
        return static_cast<int>(views_.size()) - 1;
    }
    // An accessor written by the test (sparse ones); returns its index.
    int accessor(const std::string& json) {
        accessors_.push_back(json);
        return static_cast<int>(accessors_.size()) - 1;
    }

    // `rest` is the JSON members besides asset, buffers, bufferViews and accessors, with a
    // trailing comma when not empty: R"("meshes":[...],"nodes":[...],)".
    [[nodiscard]] std::string gltf(const std::string& rest) const {
        return "{" + rest + R"("buffers":[{"byteLength":)" + std::to_string(bin_.size()) +
               R"(,"uri":"data:application/octet-stream;base64,)" + base64(bin_) + "\"}]," +
               tail() + "}";
    }
    [[nodiscard]] std::string glb(const std::string& rest) const {
        std::string json = "{" + rest + R"("buffers":[{"byteLength":)" +
                           std::to_string(bin_.size()) + "}]," + tail() + "}";
        while (json.size() % 4 != 0) {
            json += ' ';
        }
        std::string out = "glTF";
        put32(out, 2);
        put32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin_.size()));
        put32(out, static_cast<std::uint32_t>(json.size()));
        out += "JSON";
        out += json;
        put32(out, static_cast<std::uint32_t>(bin_.size()));
        out += std::string("BIN\0", 4);
        out += bin_;
        return out;
    }

    static void put32(std::string& out, std::uint32_t value) {
        for (int b = 0; b < 4; ++b) {
            out += static_cast<char>((value >> (8 * b)) & 0xFFU);
        }
    }

    static std::string base64(const std::string& bytes) {
        static constexpr char kDigits[] =
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < bytes.size(); i += 3) {
            std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16U;
            if (i + 1 < bytes.size()) {
                group |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1])) << 8U;
            }
            if (i + 2 < bytes.size()) {
                group |= static_cast<std::uint8_t>(bytes[i + 2]);
            }
            out += kDigits[(group >> 18U) & 63U];
            out += kDigits[(group >> 12U) & 63U];
            out += i + 1 < bytes.size() ? kDigits[(group >> 6U) & 63U] : '=';
            out += i + 2 < bytes.size() ? kDigits[group & 63U] : '=';
        }
        return out;
    }

  private:
    static std::size_t countOf(std::size_t values, const std::string& type) {
        const std::size_t components = type == "SCALAR" ? 1
                                       : type == "VEC2" ? 2
                                       : type == "VEC3" ? 3
                                                        : 4;
        return values / components;
    }

    int add(const void* data, std::size_t size, int componentType, std::size_t count,
            const char* type) {
        const int index = view(data, size);
        return accessor(R"({"bufferView":)" + std::to_string(index) + R"(,"componentType":)" +
                        std::to_string(componentType) + R"(,"count":)" + std::to_string(count) +
                        R"(,"type":")" + type + "\"}");
    }

    [[nodiscard]] std::string tail() const {
        return R"("asset":{"version":"2.0"},"bufferViews":[)" + join(views_) +
               R"(],"accessors":[)" + join(accessors_) + "]";
    }

    static std::string join(const std::vector<std::string>& items) {
        std::string out;
        for (const std::string& item : items) {
            out += (out.empty() ? "" : ",") + item;
        }
        return out;
    }

    std::string bin_;
    std::vector<std::string> views_;
    std::vector<std::string> accessors_;
};

}  // namespace igstudio::testing
