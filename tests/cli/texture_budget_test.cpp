// Big texture images are decoded scaled down to the budget of the view (twice its longer side,
// as a power of two, within the GL limit), whatever their format or suffix, their aspect kept.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QColor>
#include <QImage>
#include <QImageWriter>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/io/image_io.hpp"

namespace igstudio {
namespace {

TEST(TextureBudget, IsThePowerOfTwoAtOrAboveTwiceTheViewWithinTheGlLimit) {
    EXPECT_EQ(textureBudget(800, 600, 16384), 2048);
    EXPECT_EQ(textureBudget(600, 800, 16384), 2048);
    EXPECT_EQ(textureBudget(1024, 768, 16384), 2048);
    EXPECT_EQ(textureBudget(1920, 1080, 16384), 4096);
    EXPECT_EQ(textureBudget(64, 48, 16384), 256);
    EXPECT_EQ(textureBudget(800, 600, 1024), 1024);
    EXPECT_EQ(textureBudget(1 << 30, 1, 8192), 8192);
}

// 4096 x 2048, the left half red, the right half blue.
QImage halves() {
    QImage image(4096, 2048, QImage::Format_RGB32);
    image.fill(QColor(230, 20, 20));
    for (int y = 0; y < image.height(); ++y) {
        auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = image.width() / 2; x < image.width(); ++x) {
            row[x] = qRgb(20, 20, 230);
        }
    }
    return image;
}

bool near(const std::uint8_t* pixel, int r, int g, int b) {
    return std::abs(pixel[0] - r) <= 8 && std::abs(pixel[1] - g) <= 8 &&
           std::abs(pixel[2] - b) <= 8 && pixel[3] == 255;
}

class BigTexture : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("igstudio-texture-budget-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

// A WEBP named .jpeg is read by its content (course textures circulate so).
TEST_F(BigTexture, IsDecodedScaledToTheBudgetInEveryFormat) {
    const QImage source = halves();
    struct Case {
        const char* name;
        const char* format;
    };
    for (const Case c :
         {Case{"map.jpg", "JPEG"}, Case{"map.png", "PNG"}, Case{"webp-named.jpeg", "WEBP"}}) {
        SCOPED_TRACE(c.name);
        if (!QImageWriter::supportedImageFormats().contains(QByteArray(c.format).toLower())) {
            continue;  // Qt without the WEBP plugin
        }
        const std::string file = (dir_ / c.name).string();
        ASSERT_TRUE(source.save(QString::fromStdString(file), c.format, 95));
        const RgbaImage image = loadImage(file, 16384, 1024);
        EXPECT_EQ(image.width, 1024);
        EXPECT_EQ(image.height, 512);
        EXPECT_TRUE(near(image.at(200, 256), 230, 20, 20));
        EXPECT_TRUE(near(image.at(824, 256), 20, 20, 230));
        // Within the budget, the image is read as it is.
        const RgbaImage whole = loadImage(file, 16384, 4096);
        EXPECT_EQ(whole.width, 4096);
        EXPECT_EQ(whole.height, 2048);
    }
}

}  // namespace
}  // namespace igstudio
