#include "core/stepper/test_sequence.h"

#include <algorithm>

namespace accelscope {

namespace {
bool is_test(const Event& e) {
    return e.type == EventType::BoxTest || e.type == EventType::PrimTest;
}

uint64_t count_steps(std::span<const Event> events) {
    return uint64_t(std::count_if(events.begin(), events.end(),
                                  [](const Event& e) { return e.type == EventType::NodeEnter; }));
}
}  // namespace

std::vector<TestRecord> test_sequence(std::span<const Event> events) {
    std::vector<TestRecord> out;
    uint64_t steps = 0;
    for (size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        steps += e.type == EventType::NodeEnter;
        if (is_test(e))
            out.push_back({e.type == EventType::BoxTest, e.node, e.flag != 0, i, steps});
    }
    return out;
}

SequenceComparison compare_test_sequences(std::span<const Event> a, std::span<const Event> b) {
    const std::vector<TestRecord> ta = test_sequence(a), tb = test_sequence(b);
    SequenceComparison c;
    c.tests_a = ta.size();
    c.tests_b = tb.size();
    const size_t n = std::min(ta.size(), tb.size());
    while (c.common < n && ta[c.common] == tb[c.common]) ++c.common;
    c.identical = c.common == ta.size() && c.common == tb.size();
    c.steps_a = count_steps(a);
    c.steps_b = count_steps(b);
    return c;
}

size_t lockstep_position(std::span<const Event> events, size_t tests) {
    size_t seen = 0;
    for (size_t i = 0; i < events.size(); ++i) {
        if (!is_test(events[i])) continue;
        if (seen == tests) return i;  // stop just before test number tests + 1
        ++seen;
    }
    return events.size();
}

size_t tests_applied(std::span<const Event> events, size_t count) {
    count = std::min(count, events.size());
    return size_t(std::count_if(events.begin(), events.begin() + std::ptrdiff_t(count), is_test));
}

}  // namespace accelscope
