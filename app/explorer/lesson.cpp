#include "app/explorer/lesson.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "app/cli/cli_params.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/bvh_param_table.h"
#include "ui/layout.h"

namespace accelscope {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool is_file_spec(const std::string& spec) {
    return !spec.empty() && spec.rfind("procedural:", 0) != 0;
}

// A kind's parameter rows and their owner: the BVH's for the kinds a BVH builder builds.
std::span<const ParamSection> sections_of(StructureKind k) {
    return built_by_bvh_builder(k) ? bvh_param_sections() : adapter_of(k).param_sections();
}
void* owner_of(AccelBuildParams& p) {
    return built_by_bvh_builder(p.kind) ? static_cast<void*>(&p.bvh)
                                        : adapter_of(p.kind).settings(p);
}

json vec3(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

const char* recording_name(RecordingKind k) {
    return k == RecordingKind::IncrementalBuild ? "incremental" : "optimisation";
}

// Reading: every accessor names the field it reads, so a message says where the file is wrong.
struct Reader {
    std::string error;

    bool fail(const std::string& field, const std::string& what) {
        if (error.empty()) error = field + ": " + what;
        return false;
    }
    static const json* get(const json& j, const char* key) {
        return j.contains(key) ? &j[key] : nullptr;
    }
    bool text(const json& j, const char* key, const std::string& field, std::string& out) {
        const json* v = get(j, key);
        if (!v) return true;
        if (!v->is_string()) return fail(field, "is not a string");
        out = v->get<std::string>();
        return true;
    }
    bool flag(const json& j, const char* key, const std::string& field, bool& out) {
        const json* v = get(j, key);
        if (!v) return true;
        if (!v->is_boolean()) return fail(field, "is not true or false");
        out = v->get<bool>();
        return true;
    }
    template <class T>
    bool count(const json& j, const char* key, const std::string& field, T& out) {
        const json* v = get(j, key);
        if (!v) return true;
        if (!v->is_number_unsigned()) return fail(field, "is not a non-negative integer");
        out = v->get<T>();
        return true;
    }
    bool real(const json& v, const std::string& field, float& out) {
        if (v.is_number()) {
            out = v.get<float>();
            return true;
        }
        if (v.is_string() && (v == "inf" || v == "-inf")) {  // JSON has no infinity
            out = v == "inf" ? std::numeric_limits<float>::infinity()
                             : -std::numeric_limits<float>::infinity();
            return true;
        }
        return fail(field, "is not a number");
    }
    bool vec(const json& j, const char* key, const std::string& field, glm::vec3& out) {
        const json* v = get(j, key);
        if (!v) return true;
        if (!v->is_array() || v->size() != 3) return fail(field, "is not [x, y, z]");
        for (int a = 0; a < 3; ++a)
            if (!real((*v)[a], field + "[" + std::to_string(a) + "]", out[a])) return false;
        return true;
    }
    bool traversal(const json& j, const char* key, const std::string& field, Traversal& out) {
        std::string name;
        if (!j.contains(key)) return true;
        if (!text(j, key, field, name)) return false;
        const std::optional<Traversal> t = parse_any_traversal(name);
        if (!t)
            return fail(field, "'" + name + "' is not a traversal (" + all_traversal_names() + ")");
        out = *t;
        return true;
    }
};

float finite_or_text(float f, json& out) {  // JSON has no infinity: "inf"
    if (std::isinf(f))
        out = f > 0 ? "inf" : "-inf";
    else
        out = f;
    return f;
}

json ray_json(const Ray& r) {
    json tmin, tmax;
    finite_or_text(r.tmin, tmin);
    finite_or_text(r.tmax, tmax);
    return {{"origin", vec3(r.origin)}, {"direction", vec3(r.dir)}, {"tmin", tmin}, {"tmax", tmax}};
}

}  // namespace

std::optional<Lesson> read_lesson(const fs::path& file, std::string& error) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) {
        error = name + ": cannot be read";
        return std::nullopt;
    }
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        error = name + ": not JSON: " + e.what();
        return std::nullopt;
    }
    Lesson l;
    Reader r;
    const auto done = [&]() -> std::optional<Lesson> {
        if (!r.error.empty()) {
            error = name + ": " + r.error;
            return std::nullopt;
        }
        return l;
    };
    if (!j.is_object()) r.fail("the file", "is not a JSON object");
    int version = 0;
    if (r.error.empty() &&
        (!j.contains("accelscope_lesson") || !j["accelscope_lesson"].is_number_integer()))
        r.fail("accelscope_lesson",
               "is missing: not a lesson file (version " + std::to_string(Lesson::kVersion) + ")");
    if (!r.error.empty()) return done();
    version = j["accelscope_lesson"].get<int>();
    if (version != Lesson::kVersion)
        r.fail("accelscope_lesson", std::to_string(version) +
                                        " is not a version this program reads (" +
                                        std::to_string(Lesson::kVersion) + ")");
    r.text(j, "title", "title", l.title);
    r.text(j, "scene", "scene", l.scene);
    r.count(j, "width", "width", l.width);
    r.count(j, "height", "height", l.height);
    if (r.error.empty() && j.contains("structure")) {
        const json& s = j["structure"];
        std::string kind = "bvh";
        if (!s.is_object()) {
            r.fail("structure", "is not an object");
        } else if (r.text(s, "kind", "structure.kind", kind)) {
            if (const std::optional<StructureKind> k = parse_structure(kind)) {
                l.structure.kind = *k;
            } else {
                r.fail("structure.kind",
                       "'" + kind + "' is not a structure (" + structure_names() + ")");
            }
        }
        if (r.error.empty() && s.contains("params")) {
            const std::string err =
                params_from_json(sections_of(l.structure.kind), owner_of(l.structure), s["params"],
                                 "structure.params");
            if (!err.empty()) r.fail(err.substr(0, err.find(':')), err.substr(err.find(':') + 2));
        }
        if (r.error.empty())
            if (const std::string err = validate(l.structure); !err.empty())
                r.fail("structure.params", err);
    }
    if (r.error.empty() && j.contains("camera")) {
        const json& c = j["camera"];
        Camera cam;
        if (!c.is_object()) {
            r.fail("camera", "is not an object");
        } else {
            r.vec(c, "eye", "camera.eye", cam.eye);
            r.vec(c, "target", "camera.target", cam.target);
            r.vec(c, "up", "camera.up", cam.up);
            if (c.contains("vfov_degrees") &&
                r.real(c["vfov_degrees"], "camera.vfov_degrees", cam.vfov_degrees) &&
                !(cam.vfov_degrees > 0.0f && cam.vfov_degrees < 180.0f))
                r.fail("camera.vfov_degrees",
                       std::to_string(cam.vfov_degrees) + " is outside the valid range (0, 180)");
            if (r.error.empty() && cam.eye == cam.target)
                r.fail("camera", "eye and target are the same point");
            l.camera = cam;
        }
    }
    if (r.error.empty() && j.contains("stepper") && !j["stepper"].is_null()) {
        const json& s = j["stepper"];
        Lesson::Stepper st;
        if (!s.is_object()) {
            r.fail("stepper", "is not an object");
        } else {
            r.text(s, "source", "stepper.source", st.source);
            if (r.error.empty() && st.source != "pixel" && st.source != "secondary" &&
                st.source != "typed")
                r.fail("stepper.source", "'" + st.source + "' is not pixel, secondary or typed");
            if (s.contains("pixel")) {
                const json& p = s["pixel"];
                if (!p.is_array() || p.size() != 2 || !p[0].is_number_unsigned() ||
                    !p[1].is_number_unsigned())
                    r.fail("stepper.pixel", "is not [x, y] (two non-negative integers)");
                else
                    st.pixel_x = p[0].get<uint32_t>(), st.pixel_y = p[1].get<uint32_t>();
            }
            if (!s.contains("ray") || !s["ray"].is_object()) {
                r.fail("stepper.ray", "is missing: {origin, direction, tmin, tmax}");
            } else {
                const json& ray = s["ray"];
                if (!ray.contains("origin") || !ray.contains("direction"))
                    r.fail("stepper.ray", "needs origin and direction");
                r.vec(ray, "origin", "stepper.ray.origin", st.ray.origin);
                r.vec(ray, "direction", "stepper.ray.direction", st.ray.dir);
                if (ray.contains("tmin")) r.real(ray["tmin"], "stepper.ray.tmin", st.ray.tmin);
                if (ray.contains("tmax")) r.real(ray["tmax"], "stepper.ray.tmax", st.ray.tmax);
                if (r.error.empty() && st.ray.dir == glm::vec3(0.0f))
                    r.fail("stepper.ray.direction", "is zero");
                if (r.error.empty() && !(st.ray.tmin >= 0.0f && st.ray.tmin <= st.ray.tmax))
                    r.fail("stepper.ray", "tmin and tmax are not 0 <= tmin <= tmax");
            }
            r.traversal(s, "traversal", "stepper.traversal", st.traversal);
            if (s.contains("compare") && !s["compare"].is_null()) {
                Traversal c = Traversal::Stack;
                if (r.traversal(s, "compare", "stepper.compare", c)) st.compare = c;
            }
            r.flag(s, "any_hit", "stepper.any_hit", st.any_hit);
            r.count(s, "position", "stepper.position", st.position);
            l.stepper = st;
        }
    }
    if (r.error.empty() && j.contains("replay") && !j["replay"].is_null()) {
        const json& p = j["replay"];
        Lesson::Replay rp;
        std::string source = recording_name(rp.source);
        if (!p.is_object()) {
            r.fail("replay", "is not an object");
        } else if (r.text(p, "source", "replay.source", source)) {
            if (source == "incremental")
                rp.source = RecordingKind::IncrementalBuild;
            else if (source != "optimisation")
                r.fail("replay.source", "'" + source + "' is not optimisation or incremental");
            r.count(p, "position", "replay.position", rp.position);
            l.replay = rp;
        }
    }
    if (r.error.empty() && j.contains("view")) {
        const json& v = j["view"];
        std::string mode;
        if (!v.is_object()) {
            r.fail("view", "is not an object");
        } else {
            if (r.text(v, "raytrace", "view.raytrace", mode) && !mode.empty()) {
                l.raytrace = parse_render_mode(mode);
                if (!l.raytrace)
                    r.fail("view.raytrace",
                           "'" + mode + "' is not a render mode (" + render_mode_names() + ")");
            }
            r.text(v, "tracer", "view.tracer", l.tracer);
        }
    }
    if (r.error.empty() && j.contains("panels")) {
        const json& p = j["panels"];
        if (!p.is_object()) {
            r.fail("panels", "is not an object");
        } else {
            r.flag(p, "hidden", "panels.hidden", l.hide_panels);
            for (const auto& [key, size] :
                 {std::pair{"left", &l.left}, std::pair{"right", &l.right},
                  std::pair{"bottom", &l.bottom}}) {
                if (!p.contains(key)) continue;
                float v = 0.0f;
                const std::string at = std::string("panels.") + key;
                if (r.real(p[key], at, v) && !(v >= 0.0f && v <= 16384.0f))
                    r.fail(at, std::to_string(v) + " is outside the valid range [0, 16384]");
                *size = v;
            }
            if (p.contains("open")) {
                if (!p["open"].is_object()) r.fail("panels.open", "is not an object");
                for (const auto& [title, open] : p["open"].items()) {
                    bool known = false;
                    for (const PanelInfo& info : panel_infos()) known |= title == info.title;
                    if (!known) r.fail("panels.open." + title, "is not a panel");
                    if (!open.is_boolean()) r.fail("panels.open." + title, "is not true or false");
                    if (r.error.empty()) l.panels.emplace_back(title, open.get<bool>());
                }
            }
        }
    }
    if (r.error.empty() && j.contains("notes")) {
        const json& notes = j["notes"];
        if (!notes.is_array()) r.fail("notes", "is not an array");
        for (size_t i = 0; r.error.empty() && i < notes.size(); ++i) {
            const std::string at = "notes[" + std::to_string(i) + "]";
            const json& n = notes[i];
            LessonNote note;
            std::string on = "stepper";
            if (!n.is_object()) {
                r.fail(at, "is not an object");
                break;
            }
            r.text(n, "on", at + ".on", on);
            if (on == "replay")
                note.on = LessonNote::On::Replay;
            else if (on != "stepper")
                r.fail(at + ".on", "'" + on + "' is not stepper or replay");
            if (!n.contains("position")) r.fail(at + ".position", "is missing");
            r.count(n, "position", at + ".position", note.position);
            if (!n.contains("text")) r.fail(at + ".text", "is missing");
            r.text(n, "text", at + ".text", note.text);
            l.notes.push_back(note);
        }
    }
    return done();
}

std::string write_lesson(const fs::path& file, Lesson l) {
    std::error_code ec;
    if (is_file_spec(l.scene)) {
        const fs::path scene = fs::absolute(l.scene, ec);
        const fs::path folder = fs::absolute(file, ec).parent_path();
        const fs::path rel = scene.lexically_relative(folder);
        if (!rel.empty()) l.scene = rel.generic_string();
    }
    json j = {{"accelscope_lesson", Lesson::kVersion}, {"title", l.title}, {"scene", l.scene}};
    if (l.width) j["width"] = l.width;
    if (l.height) j["height"] = l.height;
    j["structure"] = {
        {"kind", structure_name(l.structure.kind)},
        {"params", params_json_all(sections_of(l.structure.kind), owner_of(l.structure))}};
    if (l.camera)
        j["camera"] = {{"eye", vec3(l.camera->eye)},
                       {"target", vec3(l.camera->target)},
                       {"up", vec3(l.camera->up)},
                       {"vfov_degrees", l.camera->vfov_degrees}};
    if (l.stepper) {
        const Lesson::Stepper& s = *l.stepper;
        j["stepper"] = {{"source", s.source},
                        {"ray", ray_json(s.ray)},
                        {"traversal", traversal_name(s.traversal)},
                        {"compare", s.compare ? json(traversal_name(*s.compare)) : json()},
                        {"any_hit", s.any_hit},
                        {"position", s.position}};
        if (s.source == "pixel") j["stepper"]["pixel"] = {s.pixel_x, s.pixel_y};
    }
    if (l.replay)
        j["replay"] = {{"source", recording_name(l.replay->source)},
                       {"position", l.replay->position}};
    j["view"] = {{"raytrace", l.raytrace ? render_mode_name(*l.raytrace) : ""},
                 {"tracer", l.tracer}};
    json open = json::object();
    for (const auto& [title, is_open] : l.panels) open[title] = is_open;
    j["panels"] = {{"hidden", l.hide_panels}, {"open", open}};
    if (l.left) j["panels"]["left"] = *l.left;
    if (l.right) j["panels"]["right"] = *l.right;
    if (l.bottom) j["panels"]["bottom"] = *l.bottom;
    json notes = json::array();
    for (const LessonNote& n : l.notes)
        notes.push_back({{"on", n.on == LessonNote::On::Replay ? "replay" : "stepper"},
                         {"position", n.position},
                         {"text", n.text}});
    j["notes"] = notes;
    std::ofstream out(file);
    if (!out) return file.string() + ": cannot be written";
    out << j.dump(2) << "\n";
    out.close();
    if (!out) return file.string() + ": writing failed";
    return {};
}

std::string lesson_to_options(const Lesson& l, const fs::path& file, ExplorerOptions& o) {
    std::string scene = l.scene;
    if (is_file_spec(scene)) {
        fs::path p(scene);
        if (p.is_relative()) p = fs::absolute(file).parent_path() / p;
        p = p.lexically_normal();
        std::error_code ec;
        if (!fs::exists(p, ec))
            return file.string() + ": scene: " + p.string() +
                   " does not exist (a path relative to the lesson's folder)";
        scene = p.string();
    }
    o.scene = scene;
    o.params = l.structure.bvh;
    o.builds.clear();
    o.structure = l.structure;
    o.camera = l.camera;
    if (l.width && l.height && !o.size_given) {
        o.width = l.width;
        o.height = l.height;
    }
    o.stepper = StepperStart{};
    if (l.stepper) {
        o.stepper.enabled = true;
        o.stepper.ray = l.stepper->ray;
        o.stepper.ray_source = l.stepper->source;
        o.stepper.pixel_x = l.stepper->pixel_x;
        o.stepper.pixel_y = l.stepper->pixel_y;
        o.stepper.traversal = l.stepper->traversal;
        o.stepper.compare = l.stepper->compare;
        o.stepper.any_hit = l.stepper->any_hit;
        o.stepper.position = l.stepper->position;
    }
    o.replay = ReplayStart{};
    if (l.replay) {
        o.replay.enabled = true;
        o.replay.source = l.replay->source;
        o.replay.position = l.replay->position;
    }
    o.raytrace = l.raytrace;
    o.tracer = l.tracer;
    o.panels = l.panels;
    o.hide_panels = l.hide_panels;
    o.left = l.left;
    o.right = l.right;
    o.bottom = l.bottom;
    o.notes = l.notes;
    o.lesson = file.string();
    o.lesson_title = l.title;
    return {};
}

}  // namespace accelscope
