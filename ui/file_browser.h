#pragma once
// The explorer's file browser model (no ImGui): the listing of one folder, its sub-folders first,
// then the files whose extension is one of the supported ones (case-insensitive), both sorted by
// name; navigation to the parent, a child or a typed path. The panel draws it.
#include <filesystem>
#include <string>
#include <vector>

namespace accelscope {

class FileBrowser {
  public:
    struct Entry {
        std::string name;  // file or folder name, no path
        bool is_dir = false;
    };

    // `extensions`: lower case with the dot (".obj"), as supported_extensions() gives them.
    explicit FileBrowser(std::vector<std::string> extensions)
        : extensions_(std::move(extensions)) {}

    // Lists `dir` (made absolute); on failure keeps the previous folder and returns the error.
    std::string open(const std::filesystem::path& dir);
    std::string refresh() { return open(dir_); }
    std::string up();                             // the parent folder
    std::string enter(const std::string& child);  // a sub-folder of the current one

    bool accepts(const std::filesystem::path& file) const;  // supported extension?

    const std::filesystem::path& dir() const { return dir_; }
    const std::vector<Entry>& entries() const { return entries_; }
    const std::vector<std::string>& extensions() const { return extensions_; }

  private:
    std::vector<std::string> extensions_;
    std::filesystem::path dir_;
    std::vector<Entry> entries_;
};

}  // namespace accelscope
