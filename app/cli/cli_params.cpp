#include "app/cli/cli_params.h"

#include <sstream>
#include <string>

namespace accelscope {

namespace {

template <class T>
T& field(const ParamRow& row, void* owner) {
    return *static_cast<T*>(row.ref(owner));
}

std::string help_of(const ParamRow& row, std::span<const ParamRow> siblings) {
    std::string help = row.help;
    if (row.type == ParamType::Choice && row.choices) {
        std::string names;
        for (size_t i = 0; i < row.choices().size(); ++i)
            if (!row.allowed || row.allowed(uint8_t(i))) {
                if (!names.empty()) names += ", ";
                names += row.choices()[i];
            }
        help += ": " + names;
    }
    const std::string range = param_range_text(row, siblings);
    if (!range.empty()) help += " (" + range + ")";
    return help;
}

std::string default_text(const ParamRow& row, void* owner) {
    if (row.type == ParamType::Choice) return choice_name(row, owner);
    std::ostringstream s;
    s.precision(10);
    if (row.type == ParamType::U64)
        s << field<uint64_t>(row, owner);
    else
        s << param_value(row, owner);
    return s.str();
}

void add_row(CLI::App& cmd, const ParamRow& row, void* owner, std::span<const ParamRow> siblings,
             const std::string& group) {
    const std::string flag = std::string("--") + row.flag;
    const std::string help = help_of(row, siblings);
    CLI::Option* opt = nullptr;
    switch (row.type) {
        case ParamType::Bool:
            if (row.negated_flag)
                opt = cmd.add_flag_callback(
                    flag, [&row, owner] { field<bool>(row, owner) = false; }, help);
            else
                opt = cmd.add_flag_callback(
                    flag, [&row, owner] { field<bool>(row, owner) = true; }, help);
            break;
        case ParamType::Choice:
            opt = cmd.add_option_function<std::string>(
                flag,
                [&row, owner](const std::string& name) {
                    const std::span<const char* const> names = row.choices();
                    for (size_t i = 0; i < names.size(); ++i)
                        if (name == names[i]) {
                            field<uint8_t>(row, owner) = uint8_t(i);
                            return;
                        }
                    std::string valid;
                    for (const char* n : names) {
                        if (!valid.empty()) valid += ", ";
                        valid += n;
                    }
                    throw CLI::ValidationError(std::string(row.flag) + " = " + name +
                                               " is not a known choice; valid: " + valid);
                },
                help);
            opt->default_str(default_text(row, owner));
            break;
        case ParamType::Float:
            opt = cmd.add_option(flag, field<float>(row, owner), help);
            break;
        case ParamType::Double:
            opt = cmd.add_option(flag, field<double>(row, owner), help);
            break;
        case ParamType::U32:
            opt = cmd.add_option(flag, field<uint32_t>(row, owner), help);
            break;
        case ParamType::U64:
            opt = cmd.add_option(flag, field<uint64_t>(row, owner), help);
            break;
    }
    if (row.type != ParamType::Bool && row.type != ParamType::Choice)
        opt->default_str(default_text(row, owner));
    if (!group.empty()) opt->group(group);
}

void put(nlohmann::json& j, const ParamRow& row, const void* o) {
    void* owner = const_cast<void*>(o);
    switch (row.type) {
        case ParamType::Float:
            j[row.key] = field<float>(row, owner);
            break;
        case ParamType::Double:
            j[row.key] = field<double>(row, owner);
            break;
        case ParamType::U32:
            j[row.key] = field<uint32_t>(row, owner);
            break;
        case ParamType::U64:
            j[row.key] = field<uint64_t>(row, owner);
            break;
        case ParamType::Bool:
            j[row.key] = field<bool>(row, owner);
            break;
        case ParamType::Choice:
            j[row.key] = choice_name(row, owner);
            break;
    }
}

}  // namespace

void add_param_options(CLI::App& cmd, std::span<const ParamSection> sections, void* owner) {
    for (const ParamSection& s : sections) {
        void* sub = section_owner(s, owner);
        const std::string group = s.cli_group ? s.cli_group : "";
        for (const ParamRow& row : s.rows)
            if (row.flag) add_row(cmd, row, sub, s.rows, group);
    }
}

nlohmann::json params_json(std::span<const ParamSection> sections, const void* owner) {
    nlohmann::json j = nlohmann::json::object();
    for (const ParamSection& s : sections) {
        if (s.json_object && !section_used(s, owner)) continue;
        nlohmann::json& target = s.json_object ? j[s.json_object] : j;
        const void* sub = section_owner(s, owner);
        for (const ParamRow& row : s.rows) put(target, row, sub);
    }
    return j;
}

nlohmann::json params_json_all(std::span<const ParamSection> sections, const void* owner) {
    nlohmann::json j = nlohmann::json::object();
    for (const ParamSection& s : sections) {
        nlohmann::json& target = s.json_object ? j[s.json_object] : j;
        const void* sub = section_owner(s, owner);
        for (const ParamRow& row : s.rows) put(target, row, sub);
    }
    return j;
}

namespace {

// One value into its row's field; an error (without the name) when its type is not the row's.
std::string take(const ParamRow& row, void* owner, const nlohmann::json& v) {
    switch (row.type) {
        case ParamType::Bool:
            if (!v.is_boolean()) return "is not true or false";
            field<bool>(row, owner) = v.get<bool>();
            return {};
        case ParamType::Choice: {
            if (!v.is_string()) return "is not a name";
            const std::string name = v.get<std::string>();
            std::string valid;
            const std::span<const char* const> names = row.choices();
            for (size_t i = 0; i < names.size(); ++i) {
                if (name == names[i]) {
                    field<uint8_t>(row, owner) = uint8_t(i);
                    return {};
                }
                valid += std::string(valid.empty() ? "" : ", ") + names[i];
            }
            return "'" + name + "' is not a known choice; valid: " + valid;
        }
        case ParamType::U32:
        case ParamType::U64:
            if (!v.is_number_unsigned()) return "is not a non-negative integer";
            if (row.type == ParamType::U32) {
                if (v.get<uint64_t>() > UINT32_MAX) return "is larger than 4294967295";
                field<uint32_t>(row, owner) = v.get<uint32_t>();
            } else {
                field<uint64_t>(row, owner) = v.get<uint64_t>();
            }
            return {};
        case ParamType::Float:
        case ParamType::Double:
            if (!v.is_number()) return "is not a number";
            if (row.type == ParamType::Float)
                field<float>(row, owner) = v.get<float>();
            else
                field<double>(row, owner) = v.get<double>();
            return {};
    }
    return "has an unknown type";
}

}  // namespace

std::string params_from_json(std::span<const ParamSection> sections, void* owner,
                             const nlohmann::json& j, const std::string& where) {
    if (!j.is_object()) return where + ": is not an object";
    // Which object each key may sit in: the top level or a section's json_object.
    const auto known = [&](const std::string& object, const std::string& key) {
        for (const ParamSection& s : sections)
            if ((s.json_object ? s.json_object : "") == object)
                for (const ParamRow& row : s.rows)
                    if (key == row.key) return true;
        return false;
    };
    const auto is_object_name = [&](const std::string& key) {
        for (const ParamSection& s : sections)
            if (s.json_object && key == s.json_object) return true;
        return false;
    };
    for (const auto& [key, value] : j.items()) {
        if (is_object_name(key)) {
            if (!value.is_object()) return where + "." + key + ": is not an object";
            for (const auto& [k, v] : value.items())
                if (!known(key, k)) return where + "." + key + "." + k + ": is not a parameter";
        } else if (!known("", key)) {
            return where + "." + key + ": is not a parameter";
        }
    }
    for (const ParamSection& s : sections) {
        const nlohmann::json* from = &j;
        std::string at = where;
        if (s.json_object) {
            if (!j.contains(s.json_object)) continue;
            from = &j[s.json_object];
            at += std::string(".") + s.json_object;
        }
        void* sub = section_owner(s, owner);
        for (const ParamRow& row : s.rows)
            if (from->contains(row.key))
                if (std::string err = take(row, sub, (*from)[row.key]); !err.empty())
                    return at + "." + row.key + ": " + err;
    }
    return {};
}

}  // namespace accelscope
