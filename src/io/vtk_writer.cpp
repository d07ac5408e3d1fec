// vtk_writer.cpp: see vtk_writer.h. The XML is written by hand (no VTK library dependency).
#include "io/vtk_writer.h"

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

// A DataArray element; `values` has n_comp components per point.
template <class T>
void data_array(std::ostream& os, const char* type, const char* name, int n_comp,
                const std::vector<T>& values, bool binary) {
    os << fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                      "format=\"{}\">\n", type, name, n_comp, binary ? "binary" : "ascii");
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

// XML head of a PolyData file of n points without cells, up to the opening <Points> tag.
void point_cloud_header(std::ostream& os, int n) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt32\">\n  <PolyData>\n";
    os << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", n);
    os << "      <Points>\n";
}

}  // namespace

void write_particles_vtp(const std::string& path, const State& s, bool binary) {
    std::ostringstream os;
    const int n = s.n;
    point_cloud_header(os, n);
    data_array(os, "Float64", "position", 3, interleave(s.x, s.y, s.z, n), binary);
    os << "      </Points>\n      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    data_array(os, "Float64", "radius", 1, s.radius, binary);
    data_array(os, "Float64", "velocity", 3, interleave(s.vx, s.vy, s.vz, n), binary);
    data_array(os, "Float64", "angular_velocity", 3, interleave(s.wx, s.wy, s.wz, n), binary);
    data_array(os, "Float64", "force", 3, interleave(s.fx, s.fy, s.fz, n), binary);
    data_array(os, "Int32", "material", 1, s.material, binary);
    data_array(os, "Int64", "id", 1, s.id, binary);
    data_array(os, "Int32", "body", 1, s.body, binary);
    os << "      </PointData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    write_file_atomic(path, os.str());
}

void write_clumps_vtp(const std::string& path, const State& s, bool binary) {
    std::ostringstream os;
    const Clumps& c = s.clumps;
    const int n = c.nb;
    point_cloud_header(os, n);
    data_array(os, "Float64", "position", 3, interleave(c.x, c.y, c.z, n), binary);
    os << "      </Points>\n      <PointData Vectors=\"velocity\">\n";
    data_array(os, "Float64", "velocity", 3, interleave(c.vx, c.vy, c.vz, n), binary);
    data_array(os, "Float64", "angular_velocity", 3, interleave(c.wx, c.wy, c.wz, n), binary);
    std::vector<double> q(4 * static_cast<std::size_t>(n));
    std::vector<double> axes[3];
    for (auto& a : axes) a.resize(3 * static_cast<std::size_t>(n));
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
    os << "      </PointData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    write_file_atomic(path, os.str());
}

void write_mesh_vtp(const std::string& path, const MeshBody& body, const MeshBodyState& pose,
                    bool binary) {
    std::ostringstream os;
    const std::size_t nv = body.mesh.vertices.size(), nt = body.mesh.triangles.size();
    std::vector<double> pts(3 * nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const Vec3 w = pose.origin + rotate_about(body.axis, pose.theta, body.mesh.vertices[v]);
        pts[3 * v] = w.x;
        pts[3 * v + 1] = w.y;
        pts[3 * v + 2] = w.z;
    }
    std::vector<std::int32_t> conn(3 * nt), offs(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        for (int k = 0; k < 3; ++k) conn[3 * t + k] = body.mesh.triangles[t][k];
        offs[t] = static_cast<std::int32_t>(3 * (t + 1));
    }
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt32\">\n  <PolyData>\n";
    os << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n", nv, nt);
    os << "      <Points>\n";
    data_array(os, "Float64", "position", 3, pts, binary);
    os << "      </Points>\n      <Polys>\n";
    data_array(os, "Int32", "connectivity", 1, conn, binary);
    data_array(os, "Int32", "offsets", 1, offs, binary);
    os << "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    write_file_atomic(path, os.str());
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n"
          "  <Collection>\n";
    for (const auto& [t, f] : frames)
        os << fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
    os << "  </Collection>\n</VTKFile>\n";
    write_file_atomic(path, os.str());
}

}  // namespace rheo
