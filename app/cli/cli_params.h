#pragma once
// The parameter tables (core/params/param_table.h) on the command line and in the JSON reports:
// every row with a flag becomes an option bound to its field, its help giving the valid range and
// the default; the reports echo every row by its key.
#include <span>

#include "core/params/param_table.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#pragma GCC diagnostic pop

namespace accelscope {

// Options for the rows of `sections` that have a flag, writing into `owner` (which must outlive
// the parse). A choice is given by name; an unknown one is a parse error listing the names.
void add_param_options(CLI::App& cmd, std::span<const ParamSection> sections, void* owner);

// Every row by key, the sections with a json_object in their sub-object (written only where the
// build uses them).
nlohmann::json params_json(std::span<const ParamSection> sections, const void* owner);

// Every row of every section, used by the build or not, nested as params_json nests them: the
// whole settings, as a lesson file keeps them.
nlohmann::json params_json_all(std::span<const ParamSection> sections, const void* owner);
// Reads such an object into `owner` (rows it does not name keep their values). An unknown key, a
// value of the wrong type or an unknown choice is an error naming it from `where` on
// ("structure.params.max_leaf: ..."); the ranges are validate()'s to check.
std::string params_from_json(std::span<const ParamSection> sections, void* owner,
                             const nlohmann::json& j, const std::string& where);

}  // namespace accelscope
