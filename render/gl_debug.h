#pragma once
// Counts GL errors through KHR_debug (core in 4.3): every GL_DEBUG_TYPE_ERROR message the driver
// reports, synchronously, so a test or a run can assert "0 GL errors" without glGetError calls
// sprinkled through the code. The first few messages are kept for the report.
#include <cstdint>
#include <string>
#include <vector>

namespace accelscope {

class GlDebugCounter {
  public:
    // Installs the callback on the current context (which should be a debug context).
    GlDebugCounter();
    ~GlDebugCounter();  // uninstalls it; the context must still be current
    GlDebugCounter(const GlDebugCounter&) = delete;
    GlDebugCounter& operator=(const GlDebugCounter&) = delete;

    uint64_t errors() const { return errors_; }
    const std::vector<std::string>& messages() const { return messages_; }
    void reset() {
        errors_ = 0;
        messages_.clear();
    }

    // Called by the driver callback.
    void on_message(unsigned type, const char* message);

  private:
    uint64_t errors_ = 0;
    std::vector<std::string> messages_;
    static constexpr size_t kKeptMessages = 8;
};

}  // namespace accelscope
