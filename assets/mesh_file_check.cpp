#include "assets/mesh_file_check.h"

#include <charconv>
#include <cstring>
#include <vector>

namespace accelscope {
namespace {

// Splits text into lines (handles \n and \r\n) and lines into whitespace-separated tokens.
struct LineReader {
    std::string_view text;
    size_t pos = 0;
    size_t line_no = 0;
    bool next(std::string_view& line) {
        if (pos >= text.size()) return false;
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        line = text.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos = end + 1;
        ++line_no;
        return true;
    }
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Next token of `line` starting at `i`; empty at the end.
std::string_view token(std::string_view line, size_t& i) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    return line.substr(start, i - start);
}

bool parse_int(std::string_view tok, int64_t& v) {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    return ec == std::errc() && p == tok.data() + tok.size();
}

// A line with only whitespace or a comment.
bool blank_or_comment(std::string_view line) {
    size_t i = 0;
    const std::string_view t = token(line, i);
    return t.empty() || t[0] == '#';
}

std::string at_line(size_t n) { return "line " + std::to_string(n) + ": "; }

MeshFileCheck check_obj(std::string_view text) {
    MeshFileCheck r;
    LineReader lines{text};
    std::string_view line;
    int64_t vertices = 0, faces = 0, max_index = 0;
    size_t max_line = 0;
    while (lines.next(line)) {
        size_t i = 0;
        const std::string_view key = token(line, i);
        if (key == "v") {
            ++vertices;
        } else if (key == "f") {
            ++faces;
            for (std::string_view t = token(line, i); !t.empty(); t = token(line, i)) {
                int64_t idx = 0;
                const size_t slash = t.find('/');
                if (!parse_int(t.substr(0, slash), idx)) continue;  // let the reader judge
                if (idx == 0) {
                    r.problem = at_line(lines.line_no) + "face index 0 (OBJ indices start at 1)";
                    return r;
                }
                if (idx < 0) {  // relative: -1 is the last vertex defined so far
                    if (vertices + idx + 1 < 1) {
                        r.problem = at_line(lines.line_no) + "relative face index " +
                                    std::to_string(idx) + " out of range (" +
                                    std::to_string(vertices) + " vertices so far)";
                        return r;
                    }
                } else if (idx > max_index) {
                    max_index = idx;
                    max_line = lines.line_no;
                }
            }
        }
    }
    if (max_index > vertices) {
        r.problem = at_line(max_line) + "face index " + std::to_string(max_index) +
                    " out of range (" + std::to_string(vertices) + " vertices)";
        return r;
    }
    r.declared_faces = faces;
    return r;
}

// Without the comment ("# ..." to the end of the line).
std::string_view strip_comment(std::string_view line) {
    const size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

MeshFileCheck check_off(std::string_view text) {
    MeshFileCheck r;
    LineReader lines{text};
    std::string_view line;
    // OpenMesh's OFF reader takes neither comments nor a header without the edge count (it then
    // reads the first coordinate as the edge count). Both are common, so while checking we also
    // write the canonical form and hand that to OpenMesh when the file differs from it.
    std::string canonical;
    bool rewrite = false;
    // Header keyword, then "nv nf [ne]" on the same or a following line.
    std::vector<int64_t> counts;
    bool header = false;
    while (lines.next(line)) {
        if (blank_or_comment(line)) {
            rewrite = true;
            continue;
        }
        line = strip_comment(line);
        size_t i = 0;
        if (!header) {
            const std::string_view key = token(line, i);
            // COFF, NOFF, 4OFF, "OFF BINARY", ... carry extra columns: left to OpenMesh.
            if (key != "OFF") {
                if (key.find("OFF") == std::string_view::npos)
                    r.problem = "not an OFF file (no OFF header)";
                return r;
            }
            size_t j = i;
            if (token(line, j) == "BINARY") return r;
            header = true;
        }
        for (std::string_view t = token(line, i); !t.empty(); t = token(line, i)) {
            int64_t v = 0;
            if (!parse_int(t, v) || v < 0) {
                r.problem =
                    at_line(lines.line_no) + "bad vertex/face count '" + std::string(t) + "'";
                return r;
            }
            counts.push_back(v);
        }
        if (!counts.empty()) break;  // "nv nf [ne]" is one line
    }
    if (counts.size() < 2) {
        r.problem = "truncated OFF header (vertex and face counts missing)";
        return r;
    }
    const int64_t nv = counts[0], nf = counts[1];
    if (counts.size() != 3 || lines.line_no != 2) rewrite = true;
    canonical = "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
    for (int64_t v = 0; v < nv;) {
        if (!lines.next(line)) {
            r.problem = "truncated: the header declares " + std::to_string(nv) +
                        " vertices, the file has " + std::to_string(v);
            return r;
        }
        if (blank_or_comment(line)) {
            rewrite = true;
            continue;
        }
        ++v;
        const std::string_view body = strip_comment(line);
        rewrite |= body.size() != line.size();
        canonical.append(body);
        canonical += '\n';
    }
    for (int64_t f = 0; f < nf;) {
        if (!lines.next(line)) {
            r.problem = "truncated: the header declares " + std::to_string(nf) +
                        " faces, the file has " + std::to_string(f);
            return r;
        }
        if (blank_or_comment(line)) {
            rewrite = true;
            continue;
        }
        ++f;
        const std::string_view body = strip_comment(line);
        rewrite |= body.size() != line.size();
        canonical.append(body);
        canonical += '\n';
        size_t i = 0;
        int64_t k = 0;
        if (!parse_int(token(body, i), k) || k < 0) {
            r.problem = at_line(lines.line_no) + "bad face vertex count";
            return r;
        }
        for (int64_t c = 0; c < k; ++c) {
            int64_t idx = 0;
            if (!parse_int(token(body, i), idx)) {
                r.problem = at_line(lines.line_no) + "face has fewer than " + std::to_string(k) +
                            " vertex indices";
                return r;
            }
            if (idx < 0 || idx >= nv) {
                r.problem = at_line(lines.line_no) + "face index " + std::to_string(idx) +
                            " out of range (" + std::to_string(nv) + " vertices)";
                return r;
            }
        }
    }
    r.declared_faces = nf;
    if (rewrite) r.canonical_text = std::move(canonical);
    return r;
}

struct PlyProperty {
    bool list = false;
    std::string name;
};
struct PlyElement {
    std::string name;
    int64_t count = 0;
    std::vector<PlyProperty> props;
};

MeshFileCheck check_ply(std::string_view text) {
    MeshFileCheck r;
    LineReader lines{text};
    std::string_view line;
    if (!lines.next(line) || line.substr(0, 3) != "ply") {
        r.problem = "not a PLY file (no 'ply' magic)";
        return r;
    }
    // The header is validated strictly: OpenMesh 9's PLY reader loops forever on some malformed
    // headers (an unknown property type, for one), so it must only ever see well-formed ones.
    auto known_type = [](std::string_view t) {
        for (const char* k :
             {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
              "int16", "uint16", "int32", "uint32", "float32", "float64"})
            if (t == k) return true;
        return false;
    };
    bool ascii = false, ended = false, format = false;
    std::vector<PlyElement> elements;
    while (!ended && lines.next(line)) {
        size_t i = 0;
        const std::string_view key = token(line, i);
        if (key == "format") {
            const std::string_view f = token(line, i);
            if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian") {
                r.problem = at_line(lines.line_no) + "unknown PLY format '" + std::string(f) + "'";
                return r;
            }
            ascii = f == "ascii";
            format = true;
        } else if (key == "comment" || key == "obj_info" || key.empty()) {
            continue;
        } else if (key == "element") {
            PlyElement e;
            e.name = std::string(token(line, i));
            if (!parse_int(token(line, i), e.count) || e.count < 0) {
                r.problem = at_line(lines.line_no) + "bad element count";
                return r;
            }
            elements.push_back(std::move(e));
        } else if (key == "property") {
            if (elements.empty()) {
                r.problem = at_line(lines.line_no) + "property before any element";
                return r;
            }
            PlyProperty p;
            std::string_view t = token(line, i);
            bool types_ok = true;
            if (t == "list") {
                p.list = true;
                types_ok = known_type(token(line, i));
                t = token(line, i);
            }
            types_ok = types_ok && known_type(t);
            p.name = std::string(token(line, i));
            if (!types_ok || p.name.empty() || !token(line, i).empty()) {
                r.problem =
                    at_line(lines.line_no) + "malformed property line '" + std::string(line) + "'";
                return r;
            }
            elements.back().props.push_back(std::move(p));
        } else if (key == "end_header") {
            ended = true;
        } else {
            r.problem =
                at_line(lines.line_no) + "unknown PLY header line '" + std::string(line) + "'";
            return r;
        }
    }
    if (!ended) {
        r.problem = "PLY header has no end_header";
        return r;
    }
    if (!format) {
        r.problem = "PLY header has no format line";
        return r;
    }
    int64_t vertices = -1;
    for (const PlyElement& e : elements)
        if (e.name == "face") r.declared_faces = e.count;
    if (!ascii) return r;  // binary bodies are read (and bounds-checked) by OpenMesh
    for (const PlyElement& e : elements) {
        for (int64_t k = 0; k < e.count;) {
            if (!lines.next(line)) {
                r.problem = "truncated: the header declares " + std::to_string(e.count) + " " +
                            e.name + " elements, the file has " + std::to_string(k);
                return r;
            }
            if (blank_or_comment(line)) continue;
            ++k;
            if (e.name != "face" || vertices < 0) continue;
            size_t i = 0;
            for (const PlyProperty& p : e.props) {
                if (!p.list) {
                    token(line, i);
                    continue;
                }
                int64_t n = 0;
                if (!parse_int(token(line, i), n) || n < 0) {
                    r.problem = at_line(lines.line_no) + "bad list length in property " + p.name;
                    return r;
                }
                const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
                for (int64_t c = 0; c < n; ++c) {
                    const std::string_view t = token(line, i);
                    int64_t idx = 0;
                    if (!indices) continue;
                    if (!parse_int(t, idx)) {
                        r.problem = at_line(lines.line_no) + "bad or missing vertex index";
                        return r;
                    }
                    if (idx < 0 || idx >= vertices) {
                        r.problem = at_line(lines.line_no) + "face index " + std::to_string(idx) +
                                    " out of range (" + std::to_string(vertices) + " vertices)";
                        return r;
                    }
                }
            }
        }
        if (e.name == "vertex") vertices = e.count;
    }
    return r;
}

MeshFileCheck check_stl(std::string_view text) {
    MeshFileCheck r;
    if (text.size() >= 84) {
        uint32_t n = 0;
        std::memcpy(&n, text.data() + 80, 4);  // little-endian on every supported machine
        if (84 + 50 * uint64_t(n) == text.size()) {
            r.declared_faces = n;
            return r;
        }
    }
    size_t i = 0;
    while (i < text.size() && (is_space(text[i]) || text[i] == '\n')) ++i;
    if (text.substr(i, 5) == "solid") return r;  // ASCII
    if (text.size() < 84) {
        r.problem = "too short for a binary STL (" + std::to_string(text.size()) +
                    " bytes, the header alone is 84) and not an ASCII STL";
        return r;
    }
    uint32_t n = 0;
    std::memcpy(&n, text.data() + 80, 4);
    r.problem = "binary STL size mismatch: the header declares " + std::to_string(n) +
                " triangles (84 + 50 * " + std::to_string(n) + " = " +
                std::to_string(84 + 50 * uint64_t(n)) + " bytes) but the file has " +
                std::to_string(text.size()) + " bytes";
    return r;
}

}  // namespace

MeshFileCheck check_mesh_file(const std::string& ext, std::string_view text) {
    if (ext == ".obj") return check_obj(text);
    if (ext == ".off") return check_off(text);
    if (ext == ".ply") return check_ply(text);
    if (ext == ".stl") return check_stl(text);
    return {};
}

}  // namespace accelscope
