// --up: the model's up axis turned to the view's up, checked on rendered pixels, on the
// frames of a turntable and on the exported vertices.
#include <QImage>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

struct Box {
    float minX, minY, minZ, maxX, maxY, maxZ;
};

// An ASCII PLY of closed boxes, faces wound outwards.
std::string boxesPly(const std::vector<Box>& boxes) {
    std::ostringstream out;
    out << "ply\nformat ascii 1.0\nelement vertex " << boxes.size() * 8
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
        << boxes.size() * 12 << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Box& box : boxes) {
        for (int corner = 0; corner < 8; ++corner) {
            out << ((corner & 1) != 0 ? box.maxX : box.minX) << ' '
                << ((corner & 2) != 0 ? box.maxY : box.minY) << ' '
                << ((corner & 4) != 0 ? box.maxZ : box.minZ) << '\n';
        }
    }
    // Corner i has x from bit 0, y from bit 1, z from bit 2.
    static constexpr int kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                          {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                          {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (std::size_t box = 0; box < boxes.size(); ++box) {
        const auto first = static_cast<int>(box * 8);
        for (const auto& face : kFaces) {
            out << "3 " << first + face[0] << ' ' << first + face[1] << ' ' << first + face[2]
                << '\n';
        }
    }
    return out.str();
}

// The drawn pixels (alpha above 0 on a transparent background): their bounding box, and the row
// where the most of them are.
struct Silhouette {
    int left = 0;
    int right = -1;
    int top = 0;
    int bottom = -1;
    int widestRow = -1;
    [[nodiscard]] int width() const { return right - left + 1; }
    [[nodiscard]] int height() const { return bottom - top + 1; }
};

Silhouette silhouette(const QImage& image) {
    Silhouette s;
    s.left = image.width();
    s.top = image.height();
    int widest = 0;
    for (int y = 0; y < image.height(); ++y) {
        int count = 0;
        for (int x = 0; x < image.width(); ++x) {
            if (qAlpha(image.pixel(x, y)) == 0) {
                continue;
            }
            ++count;
            s.left = std::min(s.left, x);
            s.right = std::max(s.right, x);
            s.top = std::min(s.top, y);
            s.bottom = std::max(s.bottom, y);
        }
        if (count > widest) {
            widest = count;
            s.widestRow = y;
        }
    }
    return s;
}

class UpAxis : public CliTest {
  protected:
    void SetUp() override {
        CliTest::SetUp();
        tallZ_ = write("tall-z.ply", boxesPly({{-0.5F, -0.5F, 0.0F, 0.5F, 0.5F, 4.0F}}));
    }
    // Renders object 6 from `model` on a transparent background, without the axes.
    [[nodiscard]] Silhouette rendered(const std::string& model, const std::vector<std::string>& up,
                                      const std::string& name) const {
        std::vector<std::string> args = {"render",    "--size",          "200x200",
                                         "--no-axes", "--no-background", "--model",
                                         model,       "--keys",          "6"};
        args.insert(args.end(), up.begin(), up.end());
        args.insert(args.end(), {"-o", path(name)});
        const ProcessResult run = igstudio(args);
        EXPECT_TRUE(run.exited && run.exitCode == 0) << run.err;
        return silhouette(QImage(QString::fromStdString(path(name))));
    }
    std::string tallZ_;
};

TEST_F(UpAxis, AZUpModelStandsWithUpZAndLiesWithout) {
    const Silhouette standing = rendered(tallZ_, {"--up", "+Z"}, "standing.png");
    EXPECT_GT(standing.height(), 2 * standing.width());
    const Silhouette lying = rendered(tallZ_, {}, "lying.png");
    EXPECT_GT(lying.width(), lying.height());
}

TEST_F(UpAxis, MinusYTurnsTheModelUpsideDown) {
    // A post on a wide foot: the widest row is the foot's, low in the picture when upright.
    const std::string post = write("post.ply", boxesPly({{-1.5F, 0.0F, -1.5F, 1.5F, 0.3F, 1.5F},
                                                         {-0.3F, 0.3F, -0.3F, 0.3F, 3.0F, 0.3F}}));
    const Silhouette upright = rendered(post, {}, "upright.png");
    const Silhouette same = rendered(post, {"--up", "+Y"}, "same.png");
    const Silhouette flipped = rendered(post, {"--up", "-Y"}, "flipped.png");
    const int middle = (upright.top + upright.bottom) / 2;
    EXPECT_GT(upright.widestRow, middle);
    EXPECT_EQ(same.widestRow, upright.widestRow);
    EXPECT_LT(flipped.widestRow, (flipped.top + flipped.bottom) / 2);
}

TEST_F(UpAxis, EachOfTheSixValuesTurnsTheModel) {
    // Only the Z axes stand the Z-up post upright; the rest leave it lying.
    for (const char* up : {"+X", "-X", "+Y", "-Y", "+Z", "-Z", "+z", "-x"}) {
        SCOPED_TRACE(up);
        const Silhouette s = rendered(tallZ_, {"--up", up}, "six.png");
        const bool z = up[1] == 'Z' || up[1] == 'z';
        if (z) {
            EXPECT_GT(s.height(), 2 * s.width());
        } else {
            EXPECT_LT(s.height(), 2 * s.width());
        }
    }
}

TEST_F(UpAxis, BadValuesAreUsageErrorsNamingTheOption) {
    for (const char* bad : {"Q", "Z", "+W", "++Z", "+Z+", "", "up"}) {
        SCOPED_TRACE(bad);
        EXPECT_TRUE(
            failedWith(igstudio({"render", "--up", bad, "-o", path("bad.png")}), 2, {"--up"}));
    }
    EXPECT_TRUE(failedWith(igstudio({"render", "--up"}), 2, {"--up", "needs a value"}));
    EXPECT_TRUE(
        failedWith(igstudio({"export", "--up", "Q", "-o", path("bad.ply")}), 2, {"--up", "'Q'"}));
}

TEST_F(UpAxis, HelpListsTheOption) {
    const ProcessResult run = igstudio({"render", "--help"});
    ASSERT_TRUE(run.exited && run.exitCode == 0);
    EXPECT_NE(run.out.find("--up +X|-X|+Y|-Y|+Z|-Z"), std::string::npos) << run.out;
}

TEST_F(UpAxis, ATurntableOfAZUpModelTurnsAboutItsOwnLongAxis) {
    // A thin post: the corners of its ends, seen from above, move up and down the picture by
    // less than a pixel as it turns, so its height is constant if it turns about its own axis.
    const std::string post =
        write("post-z.ply", boxesPly({{-0.1F, -0.1F, 0.0F, 0.1F, 0.1F, 4.0F}}));
    const auto heights = [&](const std::vector<std::string>& up, const std::string& stem) {
        std::vector<std::string> args = {"record",      "--size",
                                         "160x160",     "--no-axes",
                                         "--model",     post,
                                         "--keys",      "6",
                                         "--fps",       "8",
                                         "--seconds",   "1",
                                         "--turntable", "--no-background",
                                         "-o",          path(stem + "-%d.png")};
        args.insert(args.end(), up.begin(), up.end());
        const ProcessResult run = igstudio(args);
        EXPECT_TRUE(run.exited && run.exitCode == 0) << run.err;
        std::vector<int> result;
        for (int frame = 0; frame < 8; ++frame) {
            const QImage image(
                QString::fromStdString(path(stem + "-" + std::to_string(frame) + ".png")));
            EXPECT_FALSE(image.isNull()) << frame;
            result.push_back(silhouette(image).height());
        }
        return result;
    };
    const std::vector<int> standing = heights({"--up", "+Z"}, "standing");
    const auto [low, high] = std::minmax_element(standing.begin(), standing.end());
    EXPECT_GT(*low, 100);
    EXPECT_LE(*high - *low, 1) << ::testing::PrintToString(standing);
    // The same turntable of the lying post swings it across the view: its height changes.
    const std::vector<int> lying = heights({}, "lying");
    const auto [lyingLow, lyingHigh] = std::minmax_element(lying.begin(), lying.end());
    EXPECT_GT(*lyingHigh - *lyingLow, 20) << ::testing::PrintToString(lying);
}

TEST_F(UpAxis, ExportWritesTheTurnedModel) {
    const std::string out = path("turned.ply");
    const ProcessResult run =
        igstudio({"export", "--model", tallZ_, "--keys", "6", "--up", "+Z", "--ascii", "-o", out});
    ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
    std::ifstream in(out);
    std::string line;
    while (std::getline(in, line) && line != "end_header") {
    }
    // Model (x, y, z) is shown at (x, z, -y): the bottom corner (-0.5, -0.5, 0) is at y = 0 and
    // the top corner (-0.5, -0.5, 4) at y = 4.
    std::vector<std::string> positions;
    for (int vertex = 0; vertex < 8 && std::getline(in, line); ++vertex) {
        std::istringstream words(line);
        std::string x;
        std::string y;
        std::string z;
        words >> x >> y >> z;
        positions.push_back(x + " " + y + " " + z);
    }
    ASSERT_EQ(positions.size(), 8U);
    EXPECT_EQ(positions[0], "-0.5 0 0.5");
    EXPECT_EQ(positions[4], "-0.5 4 0.5");
    EXPECT_EQ(positions[7], "0.5 4 -0.5");
}

}  // namespace
}  // namespace igstudio::cli
