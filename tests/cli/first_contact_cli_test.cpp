// First contact, as a user types it: `igstudio render --model X -o x.png` shows X, lit in a
// white light, for every sample model in data/models; its lit pixels have the material's hue.
#include <QColor>
#include <QImage>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "../common/differing_pixels.hpp"
#include "cli_fixture.hpp"
#include "scene/lighting.hpp"

namespace igstudio::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = IGSTUDIO_DATA_MODELS;

// The samples that bring colours of their own (vertex or face colours, a texture): their
// pixels are not the material's.
const std::set<std::string> kOwnColours = {"kd_cube.obj", "icosahedron_colors.off",
                                           "chess_cube.obj", "quarters_quad.gltf",
                                           "frog_points.ply"};

// The STATE options that name a sample: a profile is revolved about the axis its name says.
std::vector<std::string> modelOptions(const fs::path& file) {
    if (file.parent_path().filename() != "profiles") {
        return {"--model", file.string()};
    }
    const std::string stem = file.stem().string();
    const std::string axis = stem == "peonX" ? "x" : stem == "peonZ" ? "z" : "y";
    return {"--profile", file.string(), "--axis", axis};
}

// Every model file of data/models, in every format it holds.
std::vector<fs::path> sampleModels() {
    static const std::set<std::string> kSuffixes = {".ply", ".obj",  ".stl",
                                                    ".off", ".gltf", ".glb"};
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kModels)) {
        if (entry.is_regular_file() && kSuffixes.contains(entry.path().extension().string())) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

struct ModelPixels {
    int count = 0;          // pixels the model covers
    double hue = 0.0;       // of their mean colour, in degrees
    double saturation = 0;  // of their mean colour
};

// The pixels that are not the background (the top-left corner's colour): how many, and the hue
// of their mean colour.
ModelPixels modelPixels(const QImage& image) {
    const QColor background = image.pixelColor(0, 0);
    double sum[3] = {0, 0, 0};
    ModelPixels pixels;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            const int difference = std::max({std::abs(c.red() - background.red()),
                                             std::abs(c.green() - background.green()),
                                             std::abs(c.blue() - background.blue())});
            if (difference > 16) {
                sum[0] += c.redF();
                sum[1] += c.greenF();
                sum[2] += c.blueF();
                ++pixels.count;
            }
        }
    }
    if (pixels.count > 0) {
        const QColor mean = QColor::fromRgbF(static_cast<float>(sum[0] / pixels.count),
                                             static_cast<float>(sum[1] / pixels.count),
                                             static_cast<float>(sum[2] / pixels.count));
        pixels.hue = mean.hsvHueF() * 360.0;
        pixels.saturation = mean.hsvSaturationF();
    }
    return pixels;
}

double hueOf(const glm::vec3& colour) {
    return QColor::fromRgbF(colour.x, colour.y, colour.z).hsvHueF() * 360.0;
}

double hueDistance(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

constexpr double kHueTolerance = 8.0;  // degrees

// The median, over the pixels where `reference` has a clear colour (saturation over 0.3), of
// the hue distance between `image` and `reference` there.
double medianHueDistance(const QImage& image, const QImage& reference) {
    std::vector<double> distances;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor wanted = reference.pixelColor(x, y);
            if (wanted.hsvSaturationF() > 0.3F && wanted.valueF() > 0.2F) {
                distances.push_back(hueDistance(image.pixelColor(x, y).hsvHueF() * 360.0,
                                                wanted.hsvHueF() * 360.0));
            }
        }
    }
    if (distances.empty()) {
        return 360.0;
    }
    std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
    return distances[distances.size() / 2];
}

class FirstContactCli : public CliTest {
  protected:
    // `render` of `model` with `extra` options, at a small size, without the axes.
    QImage render(const fs::path& model, const std::vector<std::string>& extra = {}) {
        const std::string out = path("frame" + std::to_string(++frames_) + ".png");
        std::vector<std::string> args = {"render", "--size", "200x150", "--no-axes", "-o", out};
        const std::vector<std::string> named = modelOptions(model);
        args.insert(args.end(), named.begin(), named.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult result = igstudio(args);
        EXPECT_EQ(result.exitCode, 0) << model << ": " << result.err;
        return QImage(QString::fromStdString(out));
    }
    int frames_ = 0;
};

TEST_F(FirstContactCli, EverySampleIsShownLitWithTheMaterialsHue) {
    const double material = hueOf(materials()[0].diffuse);
    const QImage tetrahedron = render(kModels / "meshes" / "ant.ply", {"--keys", "1"});
    const std::vector<fs::path> samples = sampleModels();
    ASSERT_GE(samples.size(), 25U);
    for (const fs::path& model : samples) {
        const std::string name = model.filename().string();
        const QImage shown = render(model);
        ASSERT_FALSE(shown.isNull()) << name;
        // The model, not the tetrahedron; and big enough to see.
        EXPECT_GT(test::differingPixels(shown, tetrahedron), 500) << name;
        const ModelPixels pixels = modelPixels(shown);
        EXPECT_GT(pixels.count, shown.width() * shown.height() / 50) << name;
        // Lit: the seed's unlit look (F1, both lights) is another picture (but for a cloud
        // without normals, which has nothing to light it by: see OwnColoursAndTexturesShowLit).
        if (name != "frog_points.ply") {
            EXPECT_GT(test::differingPixels(shown, render(model, {"--keys", "F1 k"})), 200) << name;
        }
        if (!kOwnColours.contains(name)) {
            EXPECT_LT(hueDistance(pixels.hue, material), kHueTolerance)
                << name << ": mean hue " << pixels.hue << ", the material's " << material;
        }
    }
}

// The hue test sees the magenta light: with light 1 on, the cow's mean hue is off.
TEST_F(FirstContactCli, TheHueTestSeesTheMagentaLight) {
    const fs::path cow = kModels / "meshes" / "cow.ply";
    const double material = hueOf(materials()[0].diffuse);
    EXPECT_LT(hueDistance(modelPixels(render(cow)).hue, material), kHueTolerance);
    EXPECT_GT(hueDistance(modelPixels(render(cow, {"--keys", "k"})).hue, material),
              3 * kHueTolerance);
}

// A model that brings its texture opens textured and lit (F7); one that brings colours shows
// them lit, with their hue.
TEST_F(FirstContactCli, OwnColoursAndTexturesShowLit) {
    for (const char* name : {"chess_cube.obj", "quarters_quad.gltf"}) {
        const fs::path model = kModels / "formats" / name;
        const QImage shown = render(model);
        EXPECT_EQ(test::differingPixels(shown, render(model, {"--keys", "F7"})), 0) << name;
        EXPECT_GT(test::differingPixels(shown, render(model, {"--keys", "F4"})), 200) << name;
    }
    // Pixel by pixel, the lit colours have the hue of the unlit ones (F1 shows the colours as
    // they are): no cast, wherever the colour is strong enough to have a hue.
    for (const std::string name :
         {"formats/kd_cube.obj", "formats/icosahedron_colors.off", "clouds/frog_points.ply"}) {
        const fs::path model = kModels / name;
        const QImage lit = render(model);
        const QImage unlit = render(model, {"--keys", "F1"});
        const double distance = medianHueDistance(lit, unlit);
        EXPECT_LT(distance, kHueTolerance) << name << ": median hue distance " << distance;
    }
    // The check sees a cast: the magenta light shifts the icosahedron's colours (a red and blue
    // cube, whose colours magenta only brightens, would not show it).
    const fs::path icosahedron = kModels / "formats/icosahedron_colors.off";
    EXPECT_GT(medianHueDistance(render(icosahedron, {"--keys", "k"}),
                                render(icosahedron, {"--keys", "F1"})),
              kHueTolerance);
    // A point cloud still shows its points; without normals in its file they cannot be lit,
    // and show the file's colours as they are.
    const fs::path cloud = kModels / "clouds" / "frog_points.ply";
    EXPECT_GT(modelPixels(render(cloud)).count, 1000);
    EXPECT_EQ(test::differingPixels(render(cloud), render(cloud, {"--keys", "F1"})), 0);
}

}  // namespace
}  // namespace igstudio::cli
