#pragma once
// An allocator for big arrays read in random order (DynamicBvh::nodes, 70 MB on the 871k dragon;
// BuildPrims; Bvh): big blocks on transparent huge pages, so a search walks tens of MiB with one
// TLB entry per 2 MiB (docs/bhh-measurements.md: a quarter off binned SAH, a sixth off BHH13).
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

    // Blocks of kHugePage or more are 2 MiB aligned and marked MADV_HUGEPAGE (Debian's THP default
    // is "madvise": unmarked, they would get 4 KiB pages), so a first touch faults once per 2 MiB.
    // Where the kernel has no THP or refuses, ordinary pages; smaller blocks: operator new.
    T* allocate(size_t n) {
        if (n > (size_t(-1) - kHugePage) / sizeof(T))
            throw std::bad_array_new_length();  // rounding
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) {
            // Over-aligned types (the wide BVH's 64-byte nodes) get their alignment.
            if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__)
                return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
            return static_cast<T*>(::operator new(bytes));
        }
        const size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
        madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
        return static_cast<T*>(p);
    }
    void deallocate(T* p, size_t n) {
        if (n * sizeof(T) < kHugePage) {
            if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__)
                ::operator delete(p, std::align_val_t(alignof(T)));
            else
                ::operator delete(p);
        } else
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
