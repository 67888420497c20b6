#include "core/kdtree/kd_traversal_kind.h"

#include "core/name_table.h"

namespace accelscope {

namespace {
constexpr NameTable<KdTraversal, 5> kTable{
    {KdTraversal::Sequential, KdTraversal::Recursive, KdTraversal::Restart, KdTraversal::PushDown,
     KdTraversal::Ropes},
    {"sequential", "recursive", "restart", "push-down", "ropes"}};
}  // namespace

std::span<const KdTraversal> kd_traversals() { return kTable.all(); }
const char* kd_traversal_name(KdTraversal t) { return kTable.name(t); }
std::optional<KdTraversal> parse_kd_traversal(std::string_view name) { return kTable.parse(name); }
std::string kd_traversal_names() { return kTable.joined(); }

}  // namespace accelscope
