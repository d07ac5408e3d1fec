// vtk_writer.cpp: see vtk_writer.h. The XML is written by hand (no VTK library dependency).
#include "io/vtk_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <fmt/format.h>

#include "core/quat.h"
#include "io/atomic_file.h"

namespace rheo {

namespace {

std::string base64(const unsigned char* data, std::size_t len) {
    static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((len + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < len; i += 3) {
        const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
        out += tbl[(v >> 18) & 63];
        out += tbl[(v >> 12) & 63];
        out += tbl[(v >> 6) & 63];
        out += tbl[v & 63];
    }
    if (i < len) {
        std::uint32_t v = data[i] << 16;
        if (i + 1 < len) v |= data[i + 1] << 8;
        out += tbl[(v >> 18) & 63];
        out += tbl[(v >> 12) & 63];
        out += i + 1 < len ? tbl[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// A DataArray element; `values` has n_comp components per tuple. `tuples` > 0 adds the
// NumberOfTuples attribute (field data needs it).
template <class T>
void data_array(std::ostream& os, const char* type, const char* name, int n_comp, const std::vector<T>& values,
                bool binary, std::size_t tuples = 0) {
    os << fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" ", type, name, n_comp);
    if (tuples) os << fmt::format("NumberOfTuples=\"{}\" ", tuples);
    os << fmt::format("format=\"{}\">\n", binary ? "binary" : "ascii");
    if (binary) {
        const std::uint32_t bytes = static_cast<std::uint32_t>(values.size() * sizeof(T));
        std::vector<unsigned char> buf(sizeof(bytes) + bytes);
        std::memcpy(buf.data(), &bytes, sizeof(bytes));
        if (bytes) std::memcpy(buf.data() + sizeof(bytes), values.data(), bytes);
        os << "          " << base64(buf.data(), buf.size()) << "\n";
    } else {
        os << "         ";
        for (const T& v : values) os << ' ' << fmt::format("{}", v);
        os << "\n";
    }
    os << "        </DataArray>\n";
}

// A field-data array of doubles (one tuple of values.size() components).
void field_doubles(std::ostream& os, const char* name, const std::vector<double>& values) {
    data_array(os, "Float64", name, static_cast<int>(values.size()), values, false, 1);
}

// A field-data string array, in VTK's ASCII form for strings: the character codes of each
// string followed by a 0.
void field_strings(std::ostream& os, const char* name, const std::vector<std::string>& values) {
    os << fmt::format("        <DataArray type=\"String\" Name=\"{}\" NumberOfComponents=\"1\" "
                      "NumberOfTuples=\"{}\" format=\"ascii\">\n         ", name, values.size());
    for (const std::string& v : values) {
        for (const unsigned char c : v) os << ' ' << static_cast<int>(c);
        os << " 0";
    }
    os << "\n        </DataArray>\n";
}

std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b,
                               const std::vector<double>& c, int n) {
    std::vector<double> out(3 * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        out[3 * i] = a[i];
        out[3 * i + 1] = b[i];
        out[3 * i + 2] = c[i];
    }
    return out;
}

std::vector<double> magnitude(const std::vector<double>& a, const std::vector<double>& b,
                              const std::vector<double>& c, std::size_t n) {
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = std::sqrt(a[i] * a[i] + b[i] * b[i] + c[i] * c[i]);
    return out;
}

void file_head(std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt32\">\n  <PolyData>\n";
}

// The opening <Piece> of a file of n_points points, n_verts vertex cells and n_polys polygons.
void piece_head(std::ostream& os, std::size_t n_points, std::size_t n_verts, std::size_t n_polys) {
    os << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n", n_points, n_verts, n_polys);
}

// <Verts>: one vertex cell per point.
void vertex_cells(std::ostream& os, std::size_t n, bool binary) {
    std::vector<std::int32_t> conn(n), offs(n);
    for (std::size_t i = 0; i < n; ++i) {
        conn[i] = static_cast<std::int32_t>(i);
        offs[i] = static_cast<std::int32_t>(i + 1);
    }
    os << "      <Verts>\n";
    data_array(os, "Int32", "connectivity", 1, conn, binary);
    data_array(os, "Int32", "offsets", 1, offs, binary);
    os << "      </Verts>\n";
}

// <Polys> of polygons given as vertex lists.
void polygons(std::ostream& os, const std::vector<std::vector<std::int32_t>>& polys, bool binary) {
    std::vector<std::int32_t> conn, offs;
    for (const auto& p : polys) {
        conn.insert(conn.end(), p.begin(), p.end());
        offs.push_back(static_cast<std::int32_t>(conn.size()));
    }
    os << "      <Polys>\n";
    data_array(os, "Int32", "connectivity", 1, conn, binary);
    data_array(os, "Int32", "offsets", 1, offs, binary);
    os << "      </Polys>\n";
}

void field_time(std::ostream& os, double time) {
    if (std::isnan(time)) return;
    field_doubles(os, "TIME", {time});
}

const char* kTail = "    </Piece>\n  </PolyData>\n</VTKFile>\n";

}  // namespace

void write_particles_vtp(const std::string& path, const State& s, bool binary,
                         const std::vector<std::string>* materials, double time, std::vector<int>* contacts) {
    std::ostringstream os;
    const int n = s.n;
    const auto un = static_cast<std::size_t>(n);
    file_head(os);
    if (!std::isnan(time) || materials) {
        os << "    <FieldData>\n";
        field_time(os, time);
        if (materials) field_strings(os, "material_names", *materials);
        os << "    </FieldData>\n";
    }
    piece_head(os, un, un, 0);
    os << "      <Points>\n";
    data_array(os, "Float64", "position", 3, interleave(s.x, s.y, s.z, n), binary);
    os << "      </Points>\n";
    vertex_cells(os, un, binary);
    os << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    data_array(os, "Float64", "radius", 1, s.radius, binary);
    std::vector<double> d(un);
    for (std::size_t i = 0; i < un; ++i) d[i] = 2 * s.radius[i];
    data_array(os, "Float64", "diameter", 1, d, binary);
    data_array(os, "Float64", "mass", 1, s.mass, binary);
    data_array(os, "Float64", "velocity", 3, interleave(s.vx, s.vy, s.vz, n), binary);
    data_array(os, "Float64", "speed", 1, magnitude(s.vx, s.vy, s.vz, un), binary);
    data_array(os, "Float64", "angular_velocity", 3, interleave(s.wx, s.wy, s.wz, n), binary);
    data_array(os, "Float64", "force", 3, interleave(s.fx, s.fy, s.fz, n), binary);
    data_array(os, "Float64", "torque", 3, interleave(s.tx, s.ty, s.tz, n), binary);
    data_array(os, "Int32", "material", 1, s.material, binary);
    data_array(os, "Int64", "id", 1, s.id, binary);
    data_array(os, "Int32", "body", 1, s.body, binary);
    std::vector<int> own;
    std::vector<int>& c = contacts ? *contacts : own;
    particle_contact_counts(s, c);
    data_array(os, "Int32", "contacts", 1, c, binary);
    os << "      </PointData>\n" << kTail;
    write_file_atomic(path, os.str());
}

void write_clumps_vtp(const std::string& path, const State& s, bool binary, double time) {
    std::ostringstream os;
    const Clumps& c = s.clumps;
    const int n = c.nb;
    const auto un = static_cast<std::size_t>(n);
    file_head(os);
    if (!std::isnan(time)) {
        os << "    <FieldData>\n";
        field_time(os, time);
        os << "    </FieldData>\n";
    }
    piece_head(os, un, un, 0);
    os << "      <Points>\n";
    data_array(os, "Float64", "position", 3, interleave(c.x, c.y, c.z, n), binary);
    os << "      </Points>\n";
    vertex_cells(os, un, binary);
    os << "      <PointData Vectors=\"velocity\">\n";
    data_array(os, "Float64", "velocity", 3, interleave(c.vx, c.vy, c.vz, n), binary);
    data_array(os, "Float64", "speed", 1, magnitude(c.vx, c.vy, c.vz, un), binary);
    data_array(os, "Float64", "angular_velocity", 3, interleave(c.wx, c.wy, c.wz, n), binary);
    std::vector<double> q(4 * un);
    std::vector<double> axes[3];
    for (auto& a : axes) a.resize(3 * un);
    for (int b = 0; b < n; ++b) {
        const Quat qb{c.qw[b], c.qx[b], c.qy[b], c.qz[b]};
        q[4 * b] = qb.w;
        q[4 * b + 1] = qb.x;
        q[4 * b + 2] = qb.y;
        q[4 * b + 3] = qb.z;
        for (int k = 0; k < 3; ++k) {
            const Vec3 e = rotate(qb, Vec3{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0});
            axes[k][3 * b] = e.x;
            axes[k][3 * b + 1] = e.y;
            axes[k][3 * b + 2] = e.z;
        }
    }
    data_array(os, "Float64", "orientation", 4, q, binary);
    data_array(os, "Float64", "axis_1", 3, axes[0], binary);
    data_array(os, "Float64", "axis_2", 3, axes[1], binary);
    data_array(os, "Float64", "axis_3", 3, axes[2], binary);
    data_array(os, "Int32", "shape", 1, c.shape, binary);
    data_array(os, "Int32", "material", 1, c.material, binary);
    data_array(os, "Int64", "id", 1, c.id, binary);
    os << "      </PointData>\n" << kTail;
    write_file_atomic(path, os.str());
}

void write_mesh_vtp(const std::string& path, const MeshBody& body, const MeshBodyState& pose, bool binary,
                    const TriangleLoads* loads, double time) {
    std::ostringstream os;
    const std::size_t nv = body.mesh.vertices.size(), nt = body.mesh.triangles.size();
    std::vector<double> pts(3 * nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const Vec3 p = pose.origin + rotate_about(body.axis, pose.theta, body.mesh.vertices[v]);
        pts[3 * v] = p.x;
        pts[3 * v + 1] = p.y;
        pts[3 * v + 2] = p.z;
    }
    std::vector<std::vector<std::int32_t>> polys(nt);
    for (std::size_t t = 0; t < nt; ++t)
        polys[t] = {body.mesh.triangles[t][0], body.mesh.triangles[t][1], body.mesh.triangles[t][2]};
    file_head(os);
    os << "    <FieldData>\n";
    field_time(os, time);
    field_doubles(os, "origin", {pose.origin.x, pose.origin.y, pose.origin.z});
    field_doubles(os, "axis", {body.axis.x, body.axis.y, body.axis.z});
    field_doubles(os, "theta", {pose.theta});
    field_doubles(os, "body_velocity", {pose.velocity.x, pose.velocity.y, pose.velocity.z});
    field_doubles(os, "body_omega", {pose.omega});
    field_doubles(os, "body_force", {pose.force.x, pose.force.y, pose.force.z});
    field_doubles(os, "body_torque", {pose.torque.x, pose.torque.y, pose.torque.z});
    field_doubles(os, "body_contacts", {static_cast<double>(pose.contacts)});
    os << "    </FieldData>\n";
    piece_head(os, nv, 0, nt);
    os << "      <Points>\n";
    data_array(os, "Float64", "position", 3, pts, binary);
    os << "      </Points>\n";
    polygons(os, polys, binary);
    if (loads && loads->fx.size() == nt) {
        os << "      <CellData Scalars=\"force_magnitude\" Vectors=\"force\">\n";
        std::vector<double> f(3 * nt);
        for (std::size_t t = 0; t < nt; ++t) {
            f[3 * t] = loads->fx[t];
            f[3 * t + 1] = loads->fy[t];
            f[3 * t + 2] = loads->fz[t];
        }
        data_array(os, "Float64", "force", 3, f, binary);
        data_array(os, "Float64", "force_magnitude", 1, magnitude(loads->fx, loads->fy, loads->fz, nt), binary);
        data_array(os, "Int32", "contacts", 1, loads->contacts, binary);
        os << "      </CellData>\n";
    }
    os << kTail;
    write_file_atomic(path, os.str());
}

bool write_walls_vtp(const std::string& path, const Model& m, bool binary) {
    if (m.walls.empty()) return false;
    constexpr int kFacets = 64;
    // The cylinder that frames the planes' discs: the first one.
    const Wall* cyl = nullptr;
    for (const Wall& w : m.walls)
        if (w.kind == WallKind::cylinder) {
            cyl = &w;
            break;
        }
    std::vector<double> pts;
    std::vector<std::vector<std::int32_t>> polys;
    std::vector<std::int32_t> wall_of;
    auto add_point = [&](const Vec3& p) {
        pts.insert(pts.end(), {p.x, p.y, p.z});
        return static_cast<std::int32_t>(pts.size() / 3 - 1);
    };
    for (std::size_t k = 0; k < m.walls.size(); ++k) {
        const Wall& w = m.walls[k];
        if (w.kind == WallKind::cylinder) {
            const std::int32_t first = static_cast<std::int32_t>(pts.size() / 3);
            for (int i = 0; i < kFacets; ++i) {
                const double a = 2 * M_PI * i / kFacets;
                const double x = w.center_x + w.radius * std::cos(a), y = w.center_y + w.radius * std::sin(a);
                add_point({x, y, w.z_min});
                add_point({x, y, w.z_max});
            }
            for (int i = 0; i < kFacets; ++i) {
                const std::int32_t a = first + 2 * i, b = first + 2 * ((i + 1) % kFacets);
                polys.push_back({a, b, b + 1, a + 1});
                wall_of.push_back(static_cast<std::int32_t>(k));
            }
        } else {
            const Vec3 nrm = w.normal;
            const double r = cyl ? cyl->radius : 0.05;
            // The disc's centre: the cylinder's axis point on the plane (the axis is along z), else
            // the plane's own point.
            Vec3 c = w.point;
            if (cyl && std::fabs(nrm.z) > 1e-9) {
                const double x = cyl->center_x, y = cyl->center_y;
                const double z = w.point.z - (nrm.x * (x - w.point.x) + nrm.y * (y - w.point.y)) / nrm.z;
                c = {x, y, z};
            }
            const Vec3 ref = std::fabs(nrm.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
            Vec3 e1 = cross(nrm, ref);
            e1 = e1 / std::sqrt(dot(e1, e1));
            const Vec3 e2 = cross(nrm, e1);
            std::vector<std::int32_t> disc;
            for (int i = 0; i < kFacets; ++i) {
                const double a = 2 * M_PI * i / kFacets;
                disc.push_back(add_point(c + r * std::cos(a) * e1 + r * std::sin(a) * e2));
            }
            polys.push_back(disc);
            wall_of.push_back(static_cast<std::int32_t>(k));
        }
    }
    std::vector<std::string> names;
    for (const Wall& w : m.walls) names.push_back(w.name);
    std::ostringstream os;
    file_head(os);
    os << "    <FieldData>\n";
    field_strings(os, "wall_names", names);
    os << "    </FieldData>\n";
    piece_head(os, pts.size() / 3, 0, polys.size());
    os << "      <Points>\n";
    data_array(os, "Float64", "position", 3, pts, binary);
    os << "      </Points>\n";
    polygons(os, polys, binary);
    os << "      <CellData Scalars=\"wall\">\n";
    data_array(os, "Int32", "wall", 1, wall_of, binary);
    os << "      </CellData>\n" << kTail;
    write_file_atomic(path, os.str());
    return true;
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n"
          "  <Collection>\n";
    for (const auto& [t, f] : frames)
        os << fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", t, f);
    os << "  </Collection>\n</VTKFile>\n";
    write_file_atomic(path, os.str());
}

}  // namespace rheo
