// `accelscope render --out` and plain `accelscope`: a real PNG of the requested size is written.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <string>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

struct PngInfo {
    bool signature_ok = false;
    uint32_t width = 0, height = 0;
};

// The 8-byte PNG signature, then the IHDR chunk: length (4), "IHDR" (4), width (4), height (4),
// both big-endian (PNG specification, section 11.2.2).
PngInfo read_png_header(const std::filesystem::path& p) {
    PngInfo info;
    std::ifstream in(p, std::ios::binary);
    std::array<unsigned char, 24> b{};
    if (!in.read(reinterpret_cast<char*>(b.data()), b.size())) return info;
    const std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    info.signature_ok = std::equal(sig.begin(), sig.end(), b.begin()) && b[12] == 'I' &&
                        b[13] == 'H' && b[14] == 'D' && b[15] == 'R';
    auto be32 = [&](size_t o) {
        return uint32_t(b[o]) << 24 | uint32_t(b[o + 1]) << 16 | uint32_t(b[o + 2]) << 8 |
               uint32_t(b[o + 3]);
    };
    info.width = be32(16);
    info.height = be32(20);
    return info;
}

}  // namespace

TEST(CliRender, WritesPngOfTheRequestedSize) {
    TempDir dir;
    const auto out = dir / "soup.png";
    const auto r = run_accelscope(
        args("render procedural:soup:2000 --width 96 --height 64 --out", quoted(out)));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(out)) << r.output;
    const PngInfo png = read_png_header(out);
    EXPECT_TRUE(png.signature_ok);
    EXPECT_EQ(png.width, 96u);
    EXPECT_EQ(png.height, 64u);
}

// Sets (or, with nullptr, unsets) DISPLAY for the runs of one test, restoring it afterwards.
class DisplayEnv {
  public:
    explicit DisplayEnv(const char* value) {
        if (const char* d = std::getenv("DISPLAY")) saved_ = d, had_ = true;
        if (value)
            setenv("DISPLAY", value, 1);
        else
            unsetenv("DISPLAY");
    }
    ~DisplayEnv() {
        if (had_)
            setenv("DISPLAY", saved_.c_str(), 1);
        else
            unsetenv("DISPLAY");
    }

  private:
    std::string saved_;
    bool had_ = false;
};

TEST(CliRender, NoSubcommandWithoutADisplayRendersTheDefaultScene) {
    TempDir dir;
    const DisplayEnv none(nullptr);
    const auto r = run_accelscope("", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto out = dir / "accelscope-default.png";
    ASSERT_TRUE(std::filesystem::exists(out)) << r.output;
    const PngInfo png = read_png_header(out);
    EXPECT_TRUE(png.signature_ok);
    EXPECT_EQ(png.width, 1280u);
    EXPECT_EQ(png.height, 800u);
    // The render command's report: the statistics of what was drawn.
    EXPECT_NE(r.output.find("Mrays/s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
}

TEST(CliRender, NoSubcommandWithADisplayOpensTheExplorer) {
    // A display that does not exist: the explorer is what tries (and fails) to open a window there.
    TempDir dir;
    const DisplayEnv bogus(":987654");
    const auto r = run_accelscope("", dir.path());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("accelscope view:"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "accelscope-default.png"));
}

TEST(CliRender, UnwritablePngIsNamed) {
    const auto r =
        run_accelscope("render procedural:soup:200 --width 8 --height 8 --out /nonexistent/x.png");
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/x.png"), std::string::npos) << r.output;
}
