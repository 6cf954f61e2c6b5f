// A profile opened as a model (`render --model peon.ply`): drawn as its points joined in file
// order, and `--revolve` or the key `o` give exactly what `--profile FILE --axis A` draws, for
// every course profile; a model or a cloud is refused by --revolve and untouched by `o`.
#include <QImage>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "../common/differing_pixels.hpp"
#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

const std::string kModels = IGSTUDIO_DATA_MODELS;

class ProfileAsModelCli : public CliTest {
  protected:
    QImage render(const std::vector<std::string>& args) {
        const std::string out = path("frame" + std::to_string(++frames_) + ".png");
        std::vector<std::string> all = {"render", "--size", "160x120", "-o", out};
        all.insert(all.end(), args.begin(), args.end());
        const ProcessResult result = igstudio(all);
        EXPECT_EQ(result.exitCode, 0) << result.err;
        return QImage(QString::fromStdString(out));
    }
    int frames_ = 0;
};

TEST_F(ProfileAsModelCli, RevolveAndTheKeyDrawWhatProfileDraws) {
    const std::map<std::string, std::string> axes = {{"cup.ply", "y"},
                                                     {"peon.ply", "y"},
                                                     {"peonX.ply", "x"},
                                                     {"peonZ.ply", "z"},
                                                     {"peon_topdown.ply", "y"}};
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kModels + "/profiles")) {
        const std::string name = entry.path().filename().string();
        const std::string file = entry.path().string();
        SCOPED_TRACE(name);
        ++files;
        ASSERT_TRUE(axes.contains(name));
        const QImage profile = render({"--profile", file, "--axis", axes.at(name)});
        ASSERT_FALSE(profile.isNull());
        EXPECT_EQ(test::differingPixels(render({"--model", file, "--revolve"}), profile), 0);
        EXPECT_EQ(test::differingPixels(render({"--model", file, "--keys", "o"}), profile), 0);
        // Unrevolved it is the profile's line and points, not the solid: something is drawn,
        // but fewer pixels differ from the axes alone than the solid's do.
        const QImage empty = render({"--keys", "f"});  // the axes alone: no layer drawn
        const QImage shown = render({"--model", file});
        EXPECT_GT(test::differingPixels(shown, empty), 100);
        EXPECT_LT(test::differingPixels(shown, empty), test::differingPixels(profile, empty));
        // As a file: its points joined in order by `l` lines, no faces.
        const std::string obj = path("profile.obj");
        ASSERT_EQ(igstudio({"export", "--model", file, "-o", obj}).exitCode, 0);
        std::ifstream in(obj);
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        EXPECT_EQ(text.find("\nf "), std::string::npos);
        EXPECT_NE(text.find("\nl 1 2\nl 2 3\n"), std::string::npos) << text;
    }
    EXPECT_EQ(files, static_cast<int>(axes.size()));
}

TEST_F(ProfileAsModelCli, AModelOrACloudIsNoProfile) {
    for (const std::string& file :
         {kModels + "/meshes/ant.ply", kModels + "/clouds/frog_points.ply"}) {
        SCOPED_TRACE(file);
        EXPECT_TRUE(
            failedWith(igstudio({"render", "--model", file, "--revolve", "-o", path("no.png")}), 1,
                       {file, "--revolve needs a profile"}));
        EXPECT_EQ(test::differingPixels(render({"--model", file, "--keys", "o"}),
                                        render({"--model", file})),
                  0);
    }
    EXPECT_TRUE(failedWith(igstudio({"render", "--revolve", "-o", path("no.png")}), 2,
                           {"--revolve needs --model"}));
}

}  // namespace
}  // namespace igstudio::cli
