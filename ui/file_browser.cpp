#include "ui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace accelscope {

namespace fs = std::filesystem;

bool FileBrowser::accepts(const fs::path& file) const {
    std::string ext = file.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end();
}

std::string FileBrowser::open(const fs::path& dir) {
    std::error_code ec;
    fs::path abs = fs::absolute(dir.empty() ? fs::path(".") : dir, ec);
    if (ec) return dir.string() + ": " + ec.message();
    abs = abs.lexically_normal();
    if (abs.has_relative_path() && !abs.has_filename()) abs = abs.parent_path();  // no trailing '/'
    if (!fs::is_directory(abs, ec)) return abs.string() + ": not a folder";
    std::vector<Entry> dirs, files;
    fs::directory_iterator it(abs, fs::directory_options::skip_permission_denied, ec);
    if (ec) return abs.string() + ": " + ec.message();
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const fs::directory_entry& e = *it;
        std::error_code ec2;
        const std::string name = e.path().filename().string();
        if (e.is_directory(ec2))
            dirs.push_back({name, true});
        else if (e.is_regular_file(ec2) && accepts(e.path()))
            files.push_back({name, false});
    }
    const auto by_name = [](const Entry& a, const Entry& b) { return a.name < b.name; };
    std::sort(dirs.begin(), dirs.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    entries_ = std::move(dirs);
    entries_.insert(entries_.end(), files.begin(), files.end());
    dir_ = abs;
    return {};
}

std::string FileBrowser::up() {
    if (!dir_.has_relative_path()) return {};  // at the root already
    return open(dir_.parent_path());
}

std::string FileBrowser::enter(const std::string& child) { return open(dir_ / child); }

}  // namespace accelscope
