#include "app/explorer_settings.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace accelscope {

namespace fs = std::filesystem;

void ExplorerSettings::add_recent(const std::string& spec) {
    if (spec.empty()) return;
    recent.erase(std::remove(recent.begin(), recent.end(), spec), recent.end());
    recent.insert(recent.begin(), spec);
    if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

fs::path settings_dir() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return fs::path(xdg) / "accelscope";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".config" / "accelscope";
    return {};
}

ExplorerSettings read_settings(const fs::path& dir, std::string& error) {
    ExplorerSettings s;
    const fs::path file = dir / "settings.json";
    std::ifstream in(file);
    if (!in) return s;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.contains("recent") && j["recent"].is_array())
            for (const auto& r : j["recent"])
                if (r.is_string()) s.recent.push_back(r.get<std::string>());
        // Re-added oldest first, so a hand-edited file is capped and de-duplicated too.
        std::vector<std::string> listed = std::move(s.recent);
        s.recent.clear();
        for (auto it = listed.rbegin(); it != listed.rend(); ++it) s.add_recent(*it);
        if (j.contains("last_scene") && j["last_scene"].is_string()) s.last_scene = j["last_scene"].get<std::string>();
        if (j.contains("panels") && j["panels"].is_object())
            for (const auto& [name, open] : j["panels"].items())
                if (open.is_boolean()) s.panels[name] = open.get<bool>();
    } catch (const std::exception& e) {
        error = file.string() + ": " + e.what();
        return ExplorerSettings{};
    }
    return s;
}

std::string write_settings(const fs::path& dir, const ExplorerSettings& s) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return dir.string() + ": " + ec.message();
    nlohmann::json j;
    j["recent"] = s.recent;
    j["last_scene"] = s.last_scene;
    j["panels"] = nlohmann::json::object();
    for (const auto& [name, open] : s.panels) j["panels"][name] = open;
    const fs::path file = dir / "settings.json";
    const fs::path tmp = dir / "settings.json.tmp";
    {
        std::ofstream out(tmp);
        if (!out) return tmp.string() + ": cannot write";
        out << j.dump(2) << "\n";
        if (!out) return tmp.string() + ": write failed";
    }
    fs::rename(tmp, file, ec);
    if (ec) return file.string() + ": " + ec.message();
    return {};
}

}  // namespace accelscope
