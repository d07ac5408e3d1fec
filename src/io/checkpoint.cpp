// checkpoint.cpp: see checkpoint.h.
#include "io/checkpoint.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/input_file.h"
#include "io/atomic_file.h"
#include "io/bed_file.h"
#include "rheo_version.h"

namespace rheo {

namespace {

constexpr char kMagic[8] = {'R', 'H', 'E', 'O', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kHeaderBytes = 32;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw InputError(fmt::format("{}: {}", where, what));
}

// Sizes and index ranges of the loaded state against the model.
class ShapeCheck {
public:
    explicit ShapeCheck(const std::string& where) : where_(where) {}
    template <class T>
    void size(const char* name, const std::vector<T>& v, std::size_t n) const {
        if (v.size() != n)
            fail(where_, fmt::format("checkpoint field '{}' has {} entries, {} expected for this case",
                                     name, v.size(), n));
    }
    template <class T>
    void range(const char* name, const std::vector<T>& v, std::size_t used, std::int64_t lo,
               std::int64_t hi) const {
        for (std::size_t k = 0; k < used && k < v.size(); ++k)
            if (v[k] < lo || v[k] >= hi)
                fail(where_, fmt::format("checkpoint field '{}'[{}] = {} is outside [{}, {})", name, k,
                                         static_cast<std::int64_t>(v[k]), lo, hi));
    }
    // The first `used` entries (all by default) are an offset table: 0, non-decreasing, <= hi.
    template <class T>
    void monotone(const char* name, const std::vector<T>& v, std::int64_t hi,
                  std::size_t used = static_cast<std::size_t>(-1)) const {
        for (std::size_t k = 0; k < v.size() && k < used; ++k)
            if ((k == 0 && v[k] != 0) || (k > 0 && v[k] < v[k - 1]) || v[k] > hi)
                fail(where_, fmt::format("checkpoint field '{}' is not an offset table (entry {})", name, k));
    }
    [[noreturn]] void bad(const std::string& what) const { fail(where_, what); }

private:
    const std::string& where_;
};

void check_shape(const Model& m, const State& s, const std::string& where) {
    const ShapeCheck c(where);
    if (s.n < 0) c.bad(fmt::format("checkpoint particle count {} is negative", s.n));
    const auto n = static_cast<std::size_t>(s.n);
    c.size("id", s.id, n);
    c.size("material", s.material, n);
    c.range("material", s.material, n, 0, m.n_materials);
    for (const auto* v : {&s.radius, &s.mass, &s.inv_mass, &s.inv_inertia, &s.x, &s.y, &s.z, &s.vx,
                          &s.vy, &s.vz, &s.wx, &s.wy, &s.wz, &s.fx, &s.fy, &s.fz, &s.tx, &s.ty,
                          &s.tz, &s.row_max_overlap, &s.boundary_max_overlap, &s.nbr.x0, &s.nbr.y0, &s.nbr.z0})
        c.size("per-particle array", *v, n);
    c.size("pair_sum", s.pair_sum, 6 * n);
    c.size("wall_near", s.wall_near, n);
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(s.x[i] + s.y[i] + s.z[i] + s.vx[i] + s.vy[i] + s.vz[i]) || !(s.radius[i] > 0) ||
            !std::isfinite(s.radius[i]) || !(s.mass[i] > 0))
            c.bad(fmt::format("checkpoint particle {} has a non-finite position or velocity, or a radius "
                              "or mass that is not > 0", i));
    c.size("body", s.body, n);
    const Clumps& cl = s.clumps;
    if (cl.nb < 0 || cl.nb > s.n) c.bad(fmt::format("checkpoint clump count {} is out of range", cl.nb));
    const auto nb = static_cast<std::size_t>(cl.nb);
    c.range("body", s.body, n, -1, cl.nb);
    c.size("clumps.id", cl.id, nb);
    c.size("clumps.shape", cl.shape, nb);
    c.range("clumps.shape", cl.shape, nb, 0, static_cast<std::int64_t>(m.clump_shapes.size()));
    c.size("clumps.material", cl.material, nb);
    c.range("clumps.material", cl.material, nb, 0, m.n_materials);
    c.size("clumps.member_start", cl.member_start, nb + 1);
    c.monotone("clumps.member_start", cl.member_start, static_cast<std::int64_t>(cl.member.size()));
    if (nb > 0 && static_cast<std::size_t>(cl.member_start[nb]) != cl.member.size())
        c.bad("checkpoint clump member list does not match its index");
    c.range("clumps.member", cl.member, cl.member.size(), 0, s.n);
    for (const auto* v : {&cl.ox, &cl.oy, &cl.oz}) c.size("clumps member offsets", *v, cl.member.size());
    for (const auto* v : {&cl.mass, &cl.inv_mass, &cl.i1, &cl.i2, &cl.i3, &cl.x, &cl.y, &cl.z, &cl.vx,
                          &cl.vy, &cl.vz, &cl.qw, &cl.qx, &cl.qy, &cl.qz, &cl.lx, &cl.ly, &cl.lz,
                          &cl.wx, &cl.wy, &cl.wz, &cl.fx, &cl.fy, &cl.fz, &cl.tx, &cl.ty, &cl.tz})
        c.size("per-clump array", *v, nb);
    for (std::size_t b = 0; b < nb; ++b)
        if (!(cl.mass[b] > 0) || !std::isfinite(cl.x[b] + cl.y[b] + cl.z[b] + cl.qw[b] + cl.lx[b] + cl.ly[b] + cl.lz[b]))
            c.bad(fmt::format("checkpoint clump {} has a non-finite pose or a mass that is not > 0", b));
    const NeighborList& nl = s.nbr;
    if (nl.capacity < 0 || nl.capacity > (std::int64_t{1} << 40))
        c.bad(fmt::format("checkpoint neighbour capacity {} is out of range", nl.capacity));
    const auto cap = static_cast<std::size_t>(nl.capacity);
    const auto stride = static_cast<std::size_t>(m.history_stride);
    c.size("nbr.start", nl.start, n + 1);
    c.size("nbr.start_old", nl.start_old, n + 1);
    c.size("nbr.rev_start", nl.rev_start, n + 1);
    c.size("nbr.row_count", nl.row_count, n);
    c.monotone("nbr.start", nl.start, nl.capacity);
    c.monotone("nbr.start_old", nl.start_old, nl.capacity);
    c.monotone("nbr.rev_start", nl.rev_start, nl.capacity);
    for (const auto* v : {&nl.j, &nl.j_old}) c.size("nbr.j", *v, cap);
    c.size("nbr.rev_entry", nl.rev_entry, cap);
    c.size("nbr.touching", nl.touching, cap);
    c.size("nbr.result", nl.result, cap * NeighborList::kResultSize);
    c.size("nbr.hist", nl.hist, cap * stride);
    c.size("nbr.hist_old", nl.hist_old, cap * stride);
    const std::size_t used = n ? static_cast<std::size_t>(nl.start[n]) : 0;
    c.range("nbr.j", nl.j, used, 0, s.n);
    c.range("nbr.j_old", nl.j_old, n ? static_cast<std::size_t>(nl.start_old[n]) : 0, 0, s.n);
    c.range("nbr.rev_entry", nl.rev_entry, n ? static_cast<std::size_t>(nl.rev_start[n]) : 0, 0,
            static_cast<std::int64_t>(used));
    const CellGrid& g = s.grid;
    if (g.max_cells < 1 || g.max_cells > (std::int64_t{1} << 40) || g.nx < 0 || g.ny < 0 || g.nz < 0 ||
        static_cast<double>(g.nx) * g.ny * g.nz > static_cast<double>(g.max_cells))
        c.bad("checkpoint cell grid dimensions are out of range");
    c.size("grid.cell_start", g.cell_start, static_cast<std::size_t>(g.max_cells) + 2);
    c.size("grid.cell_particles", g.cell_particles, n);
    c.size("grid.particle_cell", g.particle_cell, n);
    c.range("grid.cell_particles", g.cell_particles, n, 0, s.n);
    const std::int64_t cells = static_cast<std::int64_t>(g.nx) * g.ny * g.nz;  // in use
    if (cells > 0) {
        c.range("grid.particle_cell", g.particle_cell, n, 0, cells);
        c.monotone("grid.cell_start", g.cell_start, s.n, static_cast<std::size_t>(cells) + 1);
    }
    if (s.n_walls != static_cast<int>(m.walls.size()))
        c.bad(fmt::format("checkpoint has {} walls, the case has {}", s.n_walls, m.walls.size()));
    const std::size_t nw = n * m.walls.size();
    c.size("wall_hist", s.wall_hist, nw * stride);
    c.size("wall_touch", s.wall_touch, nw);
    for (const auto* v : {&s.wall_fx, &s.wall_fy, &s.wall_fz, &s.wall_tx, &s.wall_ty, &s.wall_tz})
        c.size("wall force", *v, nw);
    const MeshContacts& mc = s.mesh;
    if (mc.slots != m.mesh_slots)
        c.bad(fmt::format("checkpoint has {} mesh slots per particle, the case {}", mc.slots, m.mesh_slots));
    const std::size_t ms = m.meshes.empty() ? 0 : n * static_cast<std::size_t>(mc.slots);
    c.size("mesh.count", mc.count, n);
    c.range("mesh.count", mc.count, n, 0, mc.slots + 1);
    c.size("mesh.body", mc.body, ms);
    c.size("mesh.triangle", mc.triangle, ms);
    c.size("mesh.hist", mc.hist, ms * stride);
    for (const auto* v : {&mc.fx, &mc.fy, &mc.fz, &mc.tx, &mc.ty, &mc.tz, &mc.bx, &mc.by, &mc.bz,
                          &mc.px, &mc.py, &mc.pz})
        c.size("mesh force", *v, ms);
    c.range("mesh.body", mc.body, ms, 0, std::max<std::int64_t>(1, static_cast<std::int64_t>(m.meshes.size())));
    for (std::size_t k = 0; k < ms; ++k) {
        const auto tris = m.meshes.empty() ? 0 : m.meshes[mc.body[k]].mesh.triangles.size();
        if (mc.triangle[k] < 0 || (static_cast<std::size_t>(mc.triangle[k]) >= tris && tris > 0))
            c.bad(fmt::format("checkpoint field 'mesh.triangle'[{}] = {} is out of range", k, mc.triangle[k]));
    }
    if (s.bodies.size() != m.meshes.size())
        c.bad(fmt::format("checkpoint has {} mesh bodies, the case has {}", s.bodies.size(), m.meshes.size()));
    if (s.drives.size() != m.meshes.size())
        c.bad(fmt::format("checkpoint has {} mesh body drives, the case has {} mesh bodies", s.drives.size(),
                          m.meshes.size()));
    for (std::size_t b = 0; b < s.drives.size(); ++b) {
        const Motion& d = s.drives[b];
        bool ok = std::isfinite(d.origin0.x + d.origin0.y + d.origin0.z + d.theta0);
        double end = 0.0;  // segments in time order from t >= 0, not overlapping
        for (const MotionSegment& g : d.segments) {
            ok = ok && std::isfinite(g.velocity.x + g.velocity.y + g.velocity.z + g.omega + g.t1) &&
                 g.t0 >= end && g.t1 >= g.t0;
            end = g.t1;
        }
        const ServoDrive& v = d.servo;
        if (v.active)
            ok = ok && std::isfinite(v.origin.x + v.origin.y + v.origin.z + v.theta + v.speed + v.time + v.omega +
                                     v.measured + v.target + v.gain + v.ramp_time) &&
                 v.stress > 0 && v.area > 0 && v.max_speed > 0 && std::fabs(norm(v.axis) - 1.0) < 1e-9 &&
                 d.segments.empty();
        if (!ok) c.bad(fmt::format("checkpoint drive of mesh body {} has a non-finite pose or velocity, or "
                                   "segments out of order, or an invalid servo", b));
    }
    if (s.step < 0) c.bad("checkpoint step count is negative");
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) {
        h ^= p[k];
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::uint64_t case_hash(const nlohmann::json& resolved) {
    nlohmann::json c = resolved;
    if (c.contains("run") && c["run"].is_object()) c["run"].erase("threads");
    const std::string text = c.dump();
    return fnv1a64(text.data(), text.size());
}

namespace {

void write_payload(ByteWriter& w, std::uint64_t hash, const std::string& kind, const State& s,
                   const ByteWriter& driver) {
    w("rheodem_version", std::string(RHEO_VERSION));
    w("case_hash", static_cast<std::int64_t>(hash));
    w("kind", kind);
    for_each_field(s, w);
    w("driver", driver.bytes());
}

std::string header_bytes(std::uint64_t payload_size, std::uint64_t checksum) {
    ByteWriter head;
    head.raw(kMagic, sizeof kMagic);
    head.pod(kCheckpointFormat);
    head.pod(kByteOrder);
    head.pod(payload_size);
    head.pod(checksum);
    return head.bytes();
}

// The payload on its way to the file: written as it comes, counted and checksummed.
class ChecksumFileSink : public ByteSink {
public:
    ChecksumFileSink(int fd, const std::string& path) : fd_(fd), path_(path) {}
    void write(const char* p, std::size_t n) override {
        write_all(fd_, p, n, path_);
        sum_ = fnv1a64(p, n, sum_);
        size_ += n;
    }
    std::uint64_t size() const { return size_; }
    std::uint64_t checksum() const { return sum_; }

private:
    int fd_;
    const std::string& path_;
    std::uint64_t sum_ = 0xcbf29ce484222325ULL, size_ = 0;
};

}  // namespace

std::string encode_checkpoint(std::uint64_t hash, const std::string& kind, const State& s,
                              const ByteWriter& driver) {
    ByteWriter w;
    write_payload(w, hash, kind, s, driver);
    const std::string& payload = w.bytes();
    return header_bytes(payload.size(), fnv1a64(payload.data(), payload.size())) + payload;
}

// Streams the payload after a placeholder header, then writes the header (size and checksum,
// known only at the end) in place: the same bytes as encode_checkpoint, without a copy of the
// State in memory.
void write_checkpoint(const std::string& path, std::uint64_t hash, const std::string& kind,
                      const State& s, const ByteWriter& driver) {
    const std::string tmp = path + ".tmp";
    write_via_temp(tmp, path, true, [&](int fd) {
        const std::string blank(kHeaderBytes, '\0');
        write_all(fd, blank.data(), blank.size(), tmp);
        ChecksumFileSink sink(fd, tmp);
        ByteWriter w(&sink);
        write_payload(w, hash, kind, s, driver);
        w.flush();
        const std::string head = header_bytes(sink.size(), sink.checksum());
        if (::pwrite(fd, head.data(), head.size(), 0) != static_cast<ssize_t>(head.size()))
            throw write_error(tmp, errno);
    });
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& where, bool verify_checksum) {
    if (bytes.size() < kHeaderBytes || bytes.compare(0, 8, kMagic, 8) != 0)
        fail(where, bytes.size() < 8 || bytes.compare(0, 8, kMagic, 8) != 0
                        ? "not a rheodem checkpoint (the file does not start with \"RHEOCKPT\")"
                        : "truncated checkpoint: the 32-byte header is incomplete");
    ByteReader h(bytes.data() + 8, kHeaderBytes - 8, where, 8);
    const auto format = h.pod<std::uint32_t>("the format version");
    const auto order = h.pod<std::uint32_t>("the byte-order mark");
    const auto size = h.pod<std::uint64_t>("the payload size");
    const auto sum = h.pod<std::uint64_t>("the checksum");
    if (order != kByteOrder) fail(where, "checkpoint written on a machine of the other byte order");
    if (format != kCheckpointFormat)
        fail(where, fmt::format("checkpoint format version {}; this rheodem ({}) reads version {} only",
                                format, RHEO_VERSION, kCheckpointFormat));
    if (size != bytes.size() - kHeaderBytes)
        fail(where, fmt::format("truncated or padded checkpoint: the header says {} payload bytes, the "
                                "file has {}", size, bytes.size() - kHeaderBytes));
    const char* payload = bytes.data() + kHeaderBytes;
    if (verify_checksum && fnv1a64(payload, size) != sum)
        fail(where, "checkpoint checksum mismatch: the file is damaged");
    ByteReader r(payload, size, where, kHeaderBytes);
    Checkpoint c;
    r("rheodem_version", c.rheodem_version);
    if (c.rheodem_version != RHEO_VERSION)
        fail(where, fmt::format("checkpoint written by rheodem {}; this is rheodem {}: resume with the "
                                "version that wrote it", c.rheodem_version.substr(0, 40), RHEO_VERSION));
    std::int64_t hash = 0;
    r("case_hash", hash);
    c.case_hash = static_cast<std::uint64_t>(hash);
    r("kind", c.kind);
    for_each_field(c.state, r);
    r("driver", c.driver);
    if (!r.at_end()) r.fail("unexpected bytes after the last record");
    return c;
}

Checkpoint read_checkpoint(const std::string& path) {
    require_regular_file(path, "checkpoint");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the checkpoint", path));
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(in.tellg());
    in.seekg(0);
    std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');  // one copy of the file
    if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
        throw InputError(fmt::format("{}: cannot read the checkpoint", path));
    return decode_checkpoint(bytes, path);
}

State restore_state(const Model& m, State loaded, const std::string& where) {
    check_shape(m, loaded, where);
    // Per-thread scratch for this process's thread count (holds nothing between steps).
    State fresh = make_state(m, particles_of(loaded));
    loaded.mesh.scratch = std::move(fresh.mesh.scratch);
    loaded.team = std::move(fresh.team);
    // The mesh candidate cache starts empty (any entry may be dropped without changing results).
    loaded.mesh.cache_slots = fresh.mesh.cache_slots;
    loaded.mesh.cache_margin = fresh.mesh.cache_margin;
    loaded.mesh.cache_ref = std::move(fresh.mesh.cache_ref);
    loaded.mesh.cache_count = std::move(fresh.mesh.cache_count);
    loaded.mesh.cache_ids = std::move(fresh.mesh.cache_ids);
    // The spatial sort's scratch (its schedule is a function of the step, so it carries on).
    loaded.sort = std::move(fresh.sort);
    loaded.sort.sorts = 0;
    return loaded;
}

}  // namespace rheo
