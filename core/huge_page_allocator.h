#pragma once
// An allocator for big arrays that are read in random order: the working trees of BHH13 and BHH15
// (DynamicBvh::nodes, 70 MB on the 871k dragon), the builders' primitive boxes and the flat BVH's
// arrays (BuildPrims, Bvh). Blocks of 2 MiB or more are 2 MiB aligned and marked for transparent
// huge pages (madvise MADV_HUGEPAGE; the system default on Debian is "madvise", so without the mark
// such a block gets 4 KiB pages). A search then walks tens of MiB with one TLB entry per 2 MiB
// instead of per 4 KiB, and a first touch faults once per 2 MiB (docs/bhh-measurements.md: a
// quarter off the binned SAH build and a sixth off BHH13 on the 871k dragon).
// Where the kernel has no THP or refuses, the block keeps ordinary pages; smaller blocks come from
// operator new.
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace accelscope {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr size_t kHugePage = size_t(2) << 20;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(size_t n) {
        if (n > (size_t(-1) - kHugePage) / sizeof(T))
            throw std::bad_array_new_length();  // rounding
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
        const size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
        madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
        return static_cast<T*>(p);
    }
    void deallocate(T* p, size_t n) {
        if (n * sizeof(T) < kHugePage)
            ::operator delete(p);
        else
            std::free(p);
    }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

// A vector on huge pages, for the big arrays of trees and builds.
template <class T>
using BigArray = std::vector<T, HugePageAllocator<T>>;

}  // namespace accelscope
