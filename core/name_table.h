#pragma once
// An enum's values with their names, in one constexpr table: the name of a value, the value of a
// name, all values in order and all names comma-separated (help texts, menus, error messages).
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace accelscope {

template <class E, size_t N>
struct NameTable {
    std::array<E, N> values;
    std::array<const char*, N> names;

    const char* name(E v) const {
        for (size_t i = 0; i < N; ++i)
            if (values[i] == v) return names[i];
        return "unknown";
    }
    std::optional<E> parse(std::string_view s) const {
        for (size_t i = 0; i < N; ++i)
            if (s == names[i]) return values[i];
        return std::nullopt;
    }
    std::span<const E> all() const { return values; }
    std::string joined() const {
        std::string s;
        for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(n);
        return s;
    }
};

}  // namespace accelscope
