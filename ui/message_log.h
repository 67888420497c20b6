#pragma once
// The explorer's messages (load errors, builds finished or cancelled, with times), shown by the
// Messages panel and kept in ExplorerState. Oldest entries go first past kMaxEntries.
#include <cstddef>
#include <deque>
#include <string>

namespace accelscope {

class MessageLog {
  public:
    enum class Level { Info, Error };
    struct Entry {
        Level level = Level::Info;
        std::string time;  // local wall-clock time, HH:MM:SS
        std::string text;
    };
    static constexpr size_t kMaxEntries = 1000;

    void info(std::string text) { add(Level::Info, std::move(text)); }
    void error(std::string text) { add(Level::Error, std::move(text)); }
    void add(Level level, std::string text);
    void clear() { entries_.clear(); }

    const std::deque<Entry>& entries() const { return entries_; }
    // True when some entry's text contains needle (tests and the CLI summary).
    bool contains(const std::string& needle) const;

  private:
    std::deque<Entry> entries_;
};

}  // namespace accelscope
