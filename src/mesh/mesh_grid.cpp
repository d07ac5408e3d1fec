// mesh_grid.cpp: construction and queries of the uniform triangle grid.
//
// Design note. Cell index along an axis is i = floor((x - origin) / h), clamped to [0, n - 1]
// in floating point before the conversion to int, so out-of-range and huge coordinates are safe.
// Construction is two counting passes (count per cell, then fill), which lists the triangles of
// every cell in ascending id order.
#include "mesh/mesh_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rheo {

namespace {

double axis(const Vec3& v, int a) noexcept { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

bool boxes_overlap(const MeshAabb& a, const MeshAabb& b) noexcept {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
           a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

}  // namespace

MeshGrid::MeshGrid(const TriangleMesh& mesh, double cell_size) {
    if (!std::isfinite(cell_size)) {
        throw std::invalid_argument("MeshGrid: cell size must be finite");
    }
    const std::size_t nt = mesh.triangles.size();
    boxes_.reserve(nt);
    MeshAabb all;
    std::vector<double> extents;
    extents.reserve(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const MeshAabb b = triangle_bounding_box(mesh, static_cast<int>(t));
        if (!is_finite(b.lo) || !is_finite(b.hi)) {
            throw std::invalid_argument("MeshGrid: mesh has non-finite vertices");
        }
        boxes_.push_back(b);
        all.expand(b.lo);
        all.expand(b.hi);
        const Vec3 e = b.hi - b.lo;
        extents.push_back(std::max({e.x, e.y, e.z}));
    }
    if (nt == 0) {
        return;
    }
    origin_ = all.lo;
    const Vec3 span = all.hi - all.lo;
    const double span_max = std::max({span.x, span.y, span.z});
    double h = cell_size;
    if (!(h > 0.0)) {
        auto mid = extents.begin() + static_cast<std::ptrdiff_t>(nt / 2);
        std::nth_element(extents.begin(), mid, extents.end());
        h = *mid;
    }
    if (!(h > 0.0)) {
        h = span_max > 0.0 ? span_max : 1.0;
    }
    // Enlarge h until the cell count is bounded.
    for (;;) {
        double cells = 1.0;
        for (int a = 0; a < 3; ++a) {
            cells *= std::max(1.0, std::ceil(axis(span, a) / h));
        }
        if (cells <= static_cast<double>(kMaxCells)) {
            break;
        }
        h *= 1.25;
    }
    h_ = h;
    for (int a = 0; a < 3; ++a) {
        n_[static_cast<std::size_t>(a)] =
            static_cast<int>(std::max(1.0, std::ceil(axis(span, a) / h_)));
    }
    const std::size_t ncells = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) *
                               static_cast<std::size_t>(n_[2]);

    first_cell_.resize(nt);
    std::vector<std::array<int, 3>> last_cell(nt);
    cell_offsets_.assign(ncells + 1, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        for (int a = 0; a < 3; ++a) {
            first_cell_[t][static_cast<std::size_t>(a)] = cell_of(axis(boxes_[t].lo, a), a);
            last_cell[t][static_cast<std::size_t>(a)] = cell_of(axis(boxes_[t].hi, a), a);
        }
    }
    const auto cell_index = [&](int ix, int iy, int iz) {
        return static_cast<std::size_t>(ix) +
               static_cast<std::size_t>(n_[0]) *
                   (static_cast<std::size_t>(iy) +
                    static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(iz));
    };
    // Pass 1 counts, pass 2 fills; `fill` walks each cell's slot range.
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<int> fill;
        if (pass == 1) {
            for (std::size_t c = 0; c < ncells; ++c) {
                cell_offsets_[c + 1] += cell_offsets_[c];
            }
            cell_triangles_.assign(static_cast<std::size_t>(cell_offsets_[ncells]), -1);
            fill.assign(cell_offsets_.begin(), cell_offsets_.end() - 1);
        }
        for (std::size_t t = 0; t < nt; ++t) {
            const auto& f = first_cell_[t];
            const auto& l = last_cell[t];
            for (int iz = f[2]; iz <= l[2]; ++iz) {
                for (int iy = f[1]; iy <= l[1]; ++iy) {
                    for (int ix = f[0]; ix <= l[0]; ++ix) {
                        const std::size_t c = cell_index(ix, iy, iz);
                        if (pass == 0) {
                            ++cell_offsets_[c + 1];
                        } else {
                            cell_triangles_[static_cast<std::size_t>(fill[c]++)] =
                                static_cast<int>(t);
                        }
                    }
                }
            }
        }
    }
}

int MeshGrid::cell_of(double x, int a) const noexcept {
    const double f = std::floor((x - axis(origin_, a)) / h_);
    const double top = static_cast<double>(n_[static_cast<std::size_t>(a)] - 1);
    if (!(f > 0.0)) {
        return 0;  // also NaN
    }
    return static_cast<int>(std::min(f, top));
}

void MeshGrid::query_sphere(const Vec3& centre, double radius_plus_margin,
                            std::vector<int>& out) const {
    out.clear();
    if (boxes_.empty() || !is_finite(centre) || !(radius_plus_margin >= 0.0) ||
        !std::isfinite(radius_plus_margin)) {
        return;
    }
    const Vec3 r{radius_plus_margin, radius_plus_margin, radius_plus_margin};
    MeshAabb q;
    q.lo = centre - r;
    q.hi = centre + r;
    std::array<int, 3> lo{};
    std::array<int, 3> hi{};
    for (int a = 0; a < 3; ++a) {
        const double top = axis(origin_, a) + h_ * n_[static_cast<std::size_t>(a)];
        if (axis(q.hi, a) < axis(origin_, a) || axis(q.lo, a) > top) {
            return;
        }
        lo[static_cast<std::size_t>(a)] = cell_of(axis(q.lo, a), a);
        hi[static_cast<std::size_t>(a)] = cell_of(axis(q.hi, a), a);
    }
    for (int iz = lo[2]; iz <= hi[2]; ++iz) {
        for (int iy = lo[1]; iy <= hi[1]; ++iy) {
            for (int ix = lo[0]; ix <= hi[0]; ++ix) {
                const std::size_t c =
                    static_cast<std::size_t>(ix) +
                    static_cast<std::size_t>(n_[0]) *
                        (static_cast<std::size_t>(iy) +
                         static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(iz));
                for (int s = cell_offsets_[c]; s < cell_offsets_[c + 1]; ++s) {
                    const int t = cell_triangles_[static_cast<std::size_t>(s)];
                    const auto& f = first_cell_[static_cast<std::size_t>(t)];
                    // Report only from the first visited cell the triangle occupies.
                    if (ix != std::max(f[0], lo[0]) || iy != std::max(f[1], lo[1]) ||
                        iz != std::max(f[2], lo[2])) {
                        continue;
                    }
                    if (boxes_overlap(boxes_[static_cast<std::size_t>(t)], q)) {
                        out.push_back(t);
                    }
                }
            }
        }
    }
    std::sort(out.begin(), out.end());
}

}  // namespace rheo
