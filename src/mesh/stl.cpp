// stl.cpp: STL parsing, detection, checking and writing.
//
// Design note. The whole file is read into memory first (STL files are small next to particle
// state), which makes the size rule, the binary decoding (little-endian, memcpy, no aliasing
// tricks) and line counting for ASCII errors simple. The ASCII grammar per solid is
//   solid [name...]  { facet normal f f f  outer loop  (vertex f f f){3}  endloop  endfacet }
//   endsolid [name...]
// read token by token (any white space, CR LF fine); the name after solid/endsolid runs to the
// end of its line. A file may end after a complete facet without "endsolid" (some exporters do
// that); ending anywhere else is an error.
#include "mesh/stl.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string_view>
#include <system_error>

#include "core/input_file.h"
#include "core/error.h"

namespace rheo {

namespace {

namespace fs = std::filesystem;

// Message text from pieces (string, string_view, numbers); avoids chains of operator+.
template <typename... Parts>
std::string cat(const Parts&... parts) {
    std::ostringstream os;
    (os << ... << parts);
    return os.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw InputError(cat("STL file '", path, "': ", what));
}

std::string read_all(const std::string& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        fail(path, "file does not exist (give the path of an existing .stl file)");
    }
    if (fs::is_directory(st)) {
        fail(path, "is a directory, not an STL file");
    }
    require_regular_file(path, "STL file");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        fail(path, "cannot be opened for reading (check the permissions)");
    }
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        fail(path, "read error while reading the file");
    }
    return data;
}

std::uint32_t load_u32_le(const char* p) {
    unsigned char b[4];
    std::memcpy(b, p, 4);
    return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
           (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float load_f32_le(const char* p) {
    const std::uint32_t u = load_u32_le(p);
    float f = 0.0f;
    static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559);
    std::memcpy(&f, &u, 4);
    return f;
}

void store_u32_le(std::string& out, std::uint32_t u) {
    for (int k = 0; k < 4; ++k) {
        out.push_back(static_cast<char>((u >> (8 * k)) & 0xffu));
    }
}

void store_f32_le(std::string& out, float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    store_u32_le(out, u);
}

// One facet as read: three vertices in file units and the line it started on (0 for binary).
struct RawFacet {
    std::array<Vec3, 3> v;
    int line = 0;
};

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto ca = static_cast<unsigned char>(a[i]);
        const auto cb = static_cast<unsigned char>(b[i]);
        if (std::tolower(ca) != std::tolower(cb)) return false;
    }
    return true;
}

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool starts_with_solid(const std::string& data) {
    std::size_t i = 0;
    while (i < data.size() && is_space(data[i])) ++i;
    return data.size() - i >= 5 && iequals(std::string_view(data).substr(i, 5), "solid") &&
           (data.size() - i == 5 || is_space(data[i + 5]));
}

class AsciiParser {
public:
    AsciiParser(const std::string& path, const std::string& data) : path_(path), data_(data) {}

    std::vector<RawFacet> parse() {
        std::vector<RawFacet> facets;
        std::string_view tok = next();
        if (!iequals(tok, "solid")) {
            error("expected 'solid' at the start of an ASCII STL file");
        }
        skip_line();
        for (;;) {
            tok = next();
            if (tok.empty()) {
                return facets;  // tolerated: missing endsolid after a complete facet
            }
            if (iequals(tok, "endsolid")) {
                skip_line();
                tok = next();
                if (tok.empty()) {
                    return facets;
                }
                if (!iequals(tok, "solid")) {
                    error(cat("expected 'solid' or the end of the file after 'endsolid', ",
                              "found '", tok, "'"));
                }
                skip_line();
                continue;
            }
            if (!iequals(tok, "facet")) {
                error(cat("expected 'facet' or 'endsolid', found '", tok, "'"));
            }
            RawFacet f;
            f.line = line_;
            expect("normal");
            for (int k = 0; k < 3; ++k) {
                (void)number("facet normal component", false);
            }
            expect("outer");
            expect("loop");
            for (auto& v : f.v) {
                expect("vertex");
                v.x = number("vertex coordinate", true);
                v.y = number("vertex coordinate", true);
                v.z = number("vertex coordinate", true);
            }
            expect("endloop");
            expect("endfacet");
            facets.push_back(f);
        }
    }

private:
    // Next white-space separated token (empty at end of file); line_ is the token's line.
    std::string_view next() {
        while (pos_ < data_.size() && is_space(data_[pos_])) {
            if (data_[pos_] == '\n') ++line_;
            ++pos_;
        }
        const std::size_t start = pos_;
        while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
        return std::string_view(data_).substr(start, pos_ - start);
    }

    void skip_line() {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    }

    void expect(std::string_view word) {
        const std::string_view tok = next();
        if (!iequals(tok, word)) {
            const std::string found = tok.empty() ? std::string("the end of the file")
                                                  : cat("'", tok, "'");
            error(cat("expected '", word, "', found ", found,
                      " (facets read 'facet normal nx ny nz / outer loop / "
                      "vertex x y z (3 times) / endloop / endfacet')"));
        }
    }

    double number(const char* what, bool must_be_finite) {
        const std::string_view tok = next();
        if (tok.empty()) {
            error(cat("expected a ", what, ", found the end of the file"));
        }
        std::string_view digits = tok;
        if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        const bool whole = ptr == digits.data() + digits.size();
        if (ec == std::errc::result_out_of_range && whole) {
            value = std::numeric_limits<double>::infinity();
        } else if (ec != std::errc() || !whole) {
            error(cat("expected a ", what, " (a decimal number), found '", tok, "'"));
        }
        if (must_be_finite && !std::isfinite(value)) {
            error(cat(what, " '", tok, "' is not a finite number (NaN and Inf are not allowed)"));
        }
        return value;
    }

    [[noreturn]] void error(const std::string& what) const {
        fail(path_, cat("line ", line_, ": ", what));
    }

    const std::string& path_;
    const std::string& data_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

std::vector<RawFacet> parse_binary(const std::string& path, const std::string& data) {
    const std::uint32_t n = load_u32_le(data.data() + 80);
    std::vector<RawFacet> facets(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const char* rec = data.data() + 84 + 50 * static_cast<std::size_t>(i);
        for (int k = 0; k < 3; ++k) {
            const char* p = rec + 12 + 12 * k;
            Vec3& v = facets[i].v[static_cast<std::size_t>(k)];
            v.x = load_f32_le(p);
            v.y = load_f32_le(p + 4);
            v.z = load_f32_le(p + 8);
            if (!is_finite(v)) {
                fail(path, cat("triangle ", i, ": vertex ", k,
                               " has a non-finite coordinate (NaN or Inf are not allowed)"));
            }
        }
    }
    return facets;
}

std::string facet_name(std::size_t i, const RawFacet& f) {
    return f.line > 0 ? cat("triangle ", i, " (line ", f.line, ")") : cat("triangle ", i);
}

}  // namespace

TriangleMesh read_stl(const std::string& path, double scale) {
    if (!(scale > 0.0) || !std::isfinite(scale)) {
        std::ostringstream os;
        os << "invalid unit scale " << scale << "; the scale must be a finite number > 0 "
           << "(1 for metres, 0.001 for millimetres)";
        fail(path, os.str());
    }
    const std::string data = read_all(path);
    if (data.empty()) {
        fail(path, "file is empty (an STL file needs at least one triangle)");
    }
    std::vector<RawFacet> facets;
    const std::uint64_t size = data.size();
    const bool size_rule =
        size >= 84 && 84 + 50 * static_cast<std::uint64_t>(load_u32_le(data.data() + 80)) == size;
    if (size_rule) {
        facets = parse_binary(path, data);
    } else if (starts_with_solid(data)) {
        // A "solid" header followed by binary bytes (NUL) is a binary file of the wrong size;
        // say so rather than reporting ASCII noise.
        const bool looks_binary = size >= 84 && data.find('\0') != std::string::npos;
        const auto binary_mismatch = [&](const std::string& ascii_problem) {
            const std::uint64_t n = load_u32_le(data.data() + 80);
            std::ostringstream os;
            os << "neither valid ASCII STL (" << ascii_problem << ") nor valid binary STL: the "
               << "header declares " << n << " triangles, which needs 84 + 50*" << n << " = "
               << 84 + 50 * n << " bytes, but the file has " << size
               << " bytes (truncated or corrupt)";
            fail(path, os.str());
        };
        try {
            facets = AsciiParser(path, data).parse();
        } catch (const InputError& e) {
            if (looks_binary) {
                binary_mismatch(e.what());
            }
            throw;
        }
        if (facets.empty() && looks_binary) {
            binary_mismatch("no facets found");
        }
    } else if (size < 84) {
        fail(path, cat("file has ", size, " bytes: too short for a binary STL (84-byte header at ",
                       "least) and it does not start with 'solid' (ASCII STL)"));
    } else {
        const std::uint64_t n = load_u32_le(data.data() + 80);
        std::ostringstream os;
        os << "truncated or corrupt binary STL: the header declares " << n << " triangles, "
           << "which needs 84 + 50*" << n << " = " << 84 + 50 * n << " bytes, but the file has "
           << size << " bytes (and it does not start with 'solid', so it is not ASCII STL)";
        fail(path, os.str());
    }
    if (facets.empty()) {
        fail(path, "file contains zero triangles (a mesh needs at least one)");
    }
    if (facets.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3)) {
        fail(path, cat("too many triangles (at most ", std::numeric_limits<int>::max() / 3, ")"));
    }

    TriangleMesh mesh;
    mesh.vertices.reserve(3 * facets.size());
    mesh.triangles.reserve(facets.size());
    for (std::size_t i = 0; i < facets.size(); ++i) {
        const RawFacet& f = facets[i];
        std::array<Vec3, 3> v{};
        for (int k = 0; k < 3; ++k) {
            v[static_cast<std::size_t>(k)] = f.v[static_cast<std::size_t>(k)] * scale;
            if (!is_finite(v[static_cast<std::size_t>(k)])) {
                fail(path, cat(facet_name(i, f), ": vertex ", k,
                               " is not finite after applying the unit scale"));
            }
        }
        if (triangle_degenerate(v[0], v[1], v[2])) {
            std::ostringstream os;
            os.precision(17);
            os << facet_name(i, f) << " is degenerate (zero area), vertices (" << f.v[0].x << ", "
               << f.v[0].y << ", " << f.v[0].z << "), (" << f.v[1].x << ", " << f.v[1].y << ", "
               << f.v[1].z << "), (" << f.v[2].x << ", " << f.v[2].y << ", " << f.v[2].z
               << "); every triangle must have non-zero area (remove or repair it in the CAD "
               << "export)";
            fail(path, os.str());
        }
        const int base = static_cast<int>(mesh.vertices.size());
        mesh.vertices.insert(mesh.vertices.end(), v.begin(), v.end());
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    weld_vertices(mesh, 0.0);
    validate_mesh(mesh, cat("STL file '", path, "'"));
    return mesh;
}

namespace {

void append_number(std::string& out, double x) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, res.ptr);
}

// "x y z" and a newline (an ASCII STL normal or vertex).
void append_xyz_line(std::string& out, const Vec3& v) {
    append_number(out, v.x);
    out.push_back(' ');
    append_number(out, v.y);
    out.push_back(' ');
    append_number(out, v.z);
    out.push_back('\n');
}

std::string sanitized_name(const std::string& name) {
    std::string s;
    for (const char c : name) {
        const auto u = static_cast<unsigned char>(c);
        s.push_back(u > 0x20 && u < 0x7f ? c : '_');
    }
    return s.empty() ? std::string("rheodem") : s;
}

}  // namespace

void write_stl(const std::string& path, const TriangleMesh& mesh, bool binary, double scale_out,
               const std::string& solid_name) {
    if (!(scale_out > 0.0) || !std::isfinite(scale_out)) {
        fail(path, "cannot write: output scale must be a finite number > 0");
    }
    const auto nv = static_cast<long long>(mesh.vertices.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (const int v : mesh.triangles[t]) {
            if (v < 0 || v >= nv) {
                fail(path, cat("cannot write: triangle ", t, " has a vertex index out of range"));
            }
        }
    }
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
        fail(path, "cannot write: too many triangles for STL");
    }
    const std::string name = sanitized_name(solid_name);
    std::string out;
    if (binary) {
        std::string header = cat("rheodem binary STL ", name);
        header.resize(80, '\0');
        out = header;
        store_u32_le(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    } else {
        out = cat("solid ", name, "\n");
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        std::array<Vec3, 3> v{};
        for (int k = 0; k < 3; ++k) {
            v[static_cast<std::size_t>(k)] =
                mesh.vertices[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])] *
                scale_out;
        }
        const Vec3 n = triangle_normal(v[0], v[1], v[2]);
        if (binary) {
            for (const Vec3& p : {n, v[0], v[1], v[2]}) {
                for (const double x : {p.x, p.y, p.z}) {
                    const auto f = static_cast<float>(x);
                    if (!std::isfinite(f)) {
                        fail(path, cat("cannot write: triangle ", t,
                                           " has a coordinate outside the float32 range"));
                    }
                    store_f32_le(out, f);
                }
            }
            out.push_back('\0');
            out.push_back('\0');
        } else {
            out += "  facet normal ";
            append_xyz_line(out, n);
            out += "    outer loop\n";
            for (const Vec3& p : v) {
                out += "      vertex ";
                append_xyz_line(out, p);
            }
            out += "    endloop\n  endfacet\n";
        }
    }
    if (!binary) {
        out += cat("endsolid ", name, "\n");
    }
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) {
            fail(path, cat("cannot write: temporary file '", tmp, "' cannot be created ",
                           "(check that the directory exists and is writable)"));
        }
        f.write(out.data(), static_cast<std::streamsize>(out.size()));
        f.close();
        if (!f) {
            std::error_code ec;
            fs::remove(tmp, ec);
            fail(path, cat("cannot write: writing the temporary file '", tmp, "' failed"));
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ec2;
        fs::remove(tmp, ec2);
        fail(path, cat("cannot write: renaming '", tmp, "' failed: ", ec.message()));
    }
}

}  // namespace rheo
