#include "app/io/exported_images.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>

#include "app/io/image_io.hpp"
#include "render/texture.hpp"

namespace igstudio {

namespace {

// The suffix a copy of an image gets. Images are read by their content, so a wrong one does
// no harm; a right one lets other programs open the copy.
std::string suffixOfImage(const std::string& bytes) {
    if (bytes.starts_with("\x89PNG")) {
        return ".png";
    }
    if (bytes.starts_with("\xFF\xD8\xFF")) {
        return ".jpg";
    }
    return ".image";
}

ExportedImage imageFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    ExportedImage image;
    image.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
        image.bytes.clear();
    }
    image.suffix = file.extension().string();
    std::transform(image.suffix.begin(), image.suffix.end(), image.suffix.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (image.suffix.empty()) {
        image.suffix = suffixOfImage(image.bytes);
    }
    return image;
}

}  // namespace

std::vector<ExportedImage> imagesToExport(const Mesh& mesh,
                                          const std::optional<std::filesystem::path>& chosen,
                                          const std::vector<ModelTexture>& own) {
    if (!mesh.hasTexcoords()) {
        return {};
    }
    if (chosen) {
        return {imageFile(*chosen)};
    }
    std::vector<ExportedImage> images;
    for (const ModelTexture& texture : own) {
        if (texture.file) {
            images.push_back(imageFile(*texture.file));
        } else {
            const std::string bytes(texture.encoded.begin(), texture.encoded.end());
            images.push_back({bytes, suffixOfImage(bytes)});
        }
    }
    if (images.empty()) {
        images.push_back({encodeImage(checkerImage(), "checker.png"), ".png"});
    }
    return images;
}

}  // namespace igstudio
