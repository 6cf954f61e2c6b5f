#include "app/io/image_io.hpp"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QImageWriter>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "core/atomic_file.hpp"
#include "core/load_error.hpp"
#include "core/write_error.hpp"

namespace igstudio {

namespace {

QByteArray encoded(const QImage& image, const std::string& file) {
    const QByteArray format = QFileInfo(QString::fromStdString(file)).suffix().toLower().toLatin1();
    const QList<QByteArray> formats = QImageWriter::supportedImageFormats();
    if (!formats.contains(format)) {
        std::string known;
        for (const QByteArray& each : formats) {
            known += (known.empty() ? "." : ", .") + each.toStdString();
        }
        throw WriteError(file + ": cannot write: " +
                         (format.isEmpty() ? std::string("the name has no suffix to say the image "
                                                         "format")
                                           : "'." + format.toStdString() +
                                                 "' is not an image format igstudio writes") +
                         "; it writes " + known + " (.png keeps every pixel exactly)");
    }
    // Encoded in memory, then written by the one atomic writer: QSaveFile was tried and
    // committed a truncated PNG under a file size limit (QImageWriter misses the short write).
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, format);
    if (!writer.write(image)) {
        throw WriteError(file + ": cannot write: " + writer.errorString().toStdString());
    }
    return bytes;
}

QImage viewOf(const RgbaImage& image) {
    return {image.pixels.data(), image.width, image.height, image.width * 4,
            QImage::Format_RGBA8888};
}

}  // namespace

void saveImage(const QImage& image, const std::string& file) {
    const QByteArray bytes = encoded(image, file);
    writeFileAtomically(
        file, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

void saveImage(const RgbaImage& image, const std::string& file) {
    saveImage(viewOf(image), file);
}

std::string encodeImage(const RgbaImage& image, const std::string& file) {
    const QByteArray bytes = encoded(viewOf(image), file);
    return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

int textureBudget(int viewWidth, int viewHeight, int maxTextureSide) {
    const long long wanted = 2LL * std::max({viewWidth, viewHeight, 128});
    long long side = 256;
    while (side < wanted && side < maxTextureSide) {
        side *= 2;
    }
    return static_cast<int>(std::min<long long>(side, std::max(maxTextureSide, 1)));
}

namespace {

// An image read through `reader`, from a file or from bytes in memory; `file` names it in
// messages.
RgbaImage readImage(QImageReader& reader, const std::string& file, int maxTextureSide,
                    int budgetSide) {
    // Course textures circulate as WEBP or PNG files named .jpeg: the bytes decide.
    reader.setDecideFormatFromContent(true);
    const long long side = std::max(maxTextureSide, 1);
    const long long limit = side * side * 4;
    constexpr long long kMegabyte = 1 << 20;
    const long long limitMegabytes = (limit + kMegabyte - 1) / kMegabyte;
    reader.setAllocationLimit(static_cast<int>(std::min<long long>(limitMegabytes, INT_MAX)));
    const QSize size = reader.size();
    const long long bytes = static_cast<long long>(size.width()) * size.height() * 4;
    if (size.isValid() && bytes > limit) {
        throw LoadError(file + ": the image is " + std::to_string(size.width()) + " x " +
                        std::to_string(size.height()) + " pixels: decoding it needs " +
                        std::to_string((bytes + kMegabyte - 1) / kMegabyte) +
                        " MB, more than the " + std::to_string(limitMegabytes) +
                        " MB allowed for the GPU's maximum texture size of " +
                        std::to_string(side) + " x " + std::to_string(side));
    }
    const int longest = std::max(size.width(), size.height());
    const int budget = std::max(budgetSide, 1);
    if (size.isValid() && longest > budget) {
        // JPEG decodes at 1/2, 1/4 or 1/8 in libjpeg itself, then Qt filters to this size;
        // other formats are decoded whole and filtered down.
        const double scale = static_cast<double>(budget) / longest;
        reader.setScaledSize(
            QSize(std::max(1, static_cast<int>(std::lround(size.width() * scale))),
                  std::max(1, static_cast<int>(std::lround(size.height() * scale)))));
    }
    QImage image = reader.read();
    if (image.isNull()) {
        throw LoadError(file + ": cannot read the image: " + reader.errorString().toStdString());
    }
    return toRgbaImage(std::move(image));
}

}  // namespace

RgbaImage loadImage(const std::string& file, int maxTextureSide, int budgetSide) {
    QImageReader reader(QString::fromStdString(file));
    return readImage(reader, file, maxTextureSide, budgetSide);
}

RgbaImage toRgbaImage(QImage image) {
    // In place where Qt can (a JPEG's RGB32 is), so a big image is not held twice.
    image.convertTo(QImage::Format_RGBA8888);
    const QImage& rgba = image;
    RgbaImage result;
    result.width = rgba.width();
    result.height = rgba.height();
    const std::size_t row = static_cast<std::size_t>(result.width) * 4U;
    result.pixels.resize(row * static_cast<std::size_t>(result.height));
    for (int y = 0; y < result.height; ++y) {
        std::memcpy(result.pixels.data() + static_cast<std::size_t>(y) * row, rgba.constScanLine(y),
                    row);
    }
    return result;
}

std::vector<std::optional<SampledImage>> decodeModelTextures(
    const std::vector<ModelTexture>& textures, const std::string& model, int maxTextureSide,
    int budgetSide, std::vector<std::string>& warnings) {
    std::vector<std::optional<SampledImage>> images;
    for (const ModelTexture& texture : textures) {
        try {
            if (texture.file) {
                images.emplace_back(
                    SampledImage{loadImage(texture.file->string(), maxTextureSide, budgetSide),
                                 texture.sampler});
                continue;
            }
            QByteArray bytes =
                QByteArray::fromRawData(reinterpret_cast<const char*>(texture.encoded.data()),
                                        static_cast<qsizetype>(texture.encoded.size()));
            QBuffer buffer(&bytes);
            buffer.open(QIODevice::ReadOnly);
            QImageReader reader(&buffer);
            images.emplace_back(SampledImage{
                readImage(reader, model + ": " + texture.origin, maxTextureSide, budgetSide),
                texture.sampler});
        } catch (const LoadError& error) {
            warnings.push_back(std::string(error.what()) + " (the model's texture)");
            images.emplace_back(std::nullopt);
        }
    }
    return images;
}

}  // namespace igstudio
