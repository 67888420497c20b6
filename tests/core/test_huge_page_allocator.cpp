// HugePageAllocator: big blocks are 2 MiB aligned and the kernel sees them as eligible for
// transparent huge pages (/proc/self/smaps, "THPeligible"); small blocks and vectors work as usual.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/huge_page_allocator.h"

using namespace accelscope;

namespace {
// The smaps field `name` of the mapping that holds address p ("" when not found).
std::string smaps_field(const void* p, const std::string& name) {
    std::ifstream in("/proc/self/smaps");
    const uintptr_t a = reinterpret_cast<uintptr_t>(p);
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = a >= lo && a < hi;
            continue;
        }
        if (inside && line.rfind(name + ":", 0) == 0) {
            std::string v = line.substr(name.size() + 1);
            v.erase(0, v.find_first_not_of(' '));
            return v;
        }
    }
    return "";
}

std::string thp_mode() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string s;
    std::getline(in, s);
    return s;
}
}  // namespace

TEST(HugePageAllocator, BigBlocksAreAlignedAndMarkedForHugePages) {
    HugePageAllocator<uint64_t> alloc;
    const size_t n = (size_t(9) << 20) / sizeof(uint64_t);  // 9 MiB
    uint64_t* p = alloc.allocate(n);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % HugePageAllocator<uint64_t>::kHugePage, 0u);
    std::memset(p, 1, n * sizeof(uint64_t));
    const std::string mode = thp_mode();
    if (mode.find("[never]") == std::string::npos && !mode.empty()) {
        EXPECT_EQ(smaps_field(p, "THPeligible"), "1") << "THP mode: " << mode;
    }
    alloc.deallocate(p, n);
}

TEST(HugePageAllocator, SmallBlocksAndVectorsWork) {
    HugePageAllocator<int> alloc;
    int* q = alloc.allocate(10);
    q[9] = 7;
    EXPECT_EQ(q[9], 7);
    alloc.deallocate(q, 10);
    std::vector<int, HugePageAllocator<int>> v;
    for (int i = 0; i < 2000000; ++i) v.push_back(i);  // grows through the 2 MiB threshold
    long long sum = 0;
    for (int x : v) sum += x;
    EXPECT_EQ(sum, 1999999LL * 2000000LL / 2);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(v.data()) % HugePageAllocator<int>::kHugePage, 0u);
}
