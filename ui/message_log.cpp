#include "ui/message_log.h"

#include <chrono>
#include <ctime>

namespace accelscope {

void MessageLog::add(Level level, std::string text) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&now, &local);
    char time[16];
    std::strftime(time, sizeof time, "%H:%M:%S", &local);
    entries_.push_back(Entry{level, time, std::move(text)});
    while (entries_.size() > kMaxEntries) entries_.pop_front();
}

bool MessageLog::contains(const std::string& needle) const {
    for (const Entry& e : entries_)
        if (e.text.find(needle) != std::string::npos) return true;
    return false;
}

}  // namespace accelscope
