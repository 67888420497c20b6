// The explorer's file browser model on a temp folder: folders first then supported files, both
// sorted, unsupported files left out (extension case-insensitive), navigation down, up, by path,
// and a bad path keeps the current listing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "assets/load_scene.h"
#include "ui/file_browser.h"

using namespace accelscope;
namespace fs = std::filesystem;

namespace {

class TempFolder {
  public:
    TempFolder() {
        path_ = fs::temp_directory_path() / ("accelscope_file_browser_" + std::to_string(getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

std::vector<std::string> names(const FileBrowser& b) {
    std::vector<std::string> n;
    for (const auto& e : b.entries()) n.push_back(e.is_dir ? e.name + "/" : e.name);
    return n;
}

}  // namespace

TEST(FileBrowser, ListsFoldersThenSupportedFilesSorted) {
    TempFolder t;
    fs::create_directories(t.path() / "zeta");
    fs::create_directories(t.path() / "alpha");
    touch(t.path() / "b.obj");
    touch(t.path() / "A.PLY");
    touch(t.path() / "scene.glb");
    touch(t.path() / "notes.txt");
    touch(t.path() / "noext");
    FileBrowser b(supported_extensions());
    ASSERT_EQ(b.open(t.path()), "");
    EXPECT_EQ(b.dir(), t.path());
    EXPECT_EQ(names(b),
              (std::vector<std::string>{"alpha/", "zeta/", "A.PLY", "b.obj", "scene.glb"}));
    EXPECT_TRUE(b.accepts("x.GLTF"));
    EXPECT_TRUE(b.accepts("dir/x.stl"));
    EXPECT_FALSE(b.accepts("x.txt"));
    EXPECT_FALSE(b.accepts("obj"));
}

TEST(FileBrowser, NavigatesDownUpAndByPath) {
    TempFolder t;
    fs::create_directories(t.path() / "sub" / "deeper");
    touch(t.path() / "sub" / "m.off");
    FileBrowser b(supported_extensions());
    ASSERT_EQ(b.open(t.path()), "");
    ASSERT_EQ(b.enter("sub"), "");
    EXPECT_EQ(b.dir(), t.path() / "sub");
    EXPECT_EQ(names(b), (std::vector<std::string>{"deeper/", "m.off"}));
    ASSERT_EQ(b.enter("deeper"), "");
    EXPECT_TRUE(b.entries().empty());
    ASSERT_EQ(b.up(), "");
    ASSERT_EQ(b.up(), "");
    EXPECT_EQ(b.dir(), t.path());
    // A path with a trailing separator and dot segments lands on the same folder.
    ASSERT_EQ(b.open(t.path().string() + "/sub/deeper/../"), "");
    EXPECT_EQ(b.dir(), t.path() / "sub");
    // Up from the root stays at the root.
    ASSERT_EQ(b.open("/"), "");
    EXPECT_EQ(b.up(), "");
    EXPECT_EQ(b.dir(), fs::path("/"));
}

TEST(FileBrowser, BadPathKeepsListing) {
    TempFolder t;
    touch(t.path() / "k.obj");
    FileBrowser b(supported_extensions());
    ASSERT_EQ(b.open(t.path()), "");
    const std::string err = b.open(t.path() / "missing");
    EXPECT_NE(err.find("not a folder"), std::string::npos) << err;
    EXPECT_NE(b.enter("k.obj"), "");  // a file is not a folder
    EXPECT_EQ(b.dir(), t.path());
    EXPECT_EQ(names(b), (std::vector<std::string>{"k.obj"}));
}
