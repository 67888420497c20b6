#include "core/bvh/traverse/traversal_kind.h"

#include "core/name_table.h"

namespace accelscope {

namespace {
constexpr NameTable<BvhTraversal, 3> kTable{
    {BvhTraversal::Stack, BvhTraversal::StackAxis, BvhTraversal::Stackless},
    {"stack", "stack-axis", "stackless"}};
}  // namespace

std::span<const BvhTraversal> bvh_traversals() { return kTable.all(); }
const char* traversal_name(BvhTraversal t) { return kTable.name(t); }
std::optional<BvhTraversal> parse_traversal(std::string_view name) { return kTable.parse(name); }
std::string traversal_names() { return kTable.joined(); }

}  // namespace accelscope
