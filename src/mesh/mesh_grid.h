// mesh_grid.h: uniform-grid broad phase over the triangles of a static mesh (body frame).
//
// Design note. The mesh's bounding box is cut into cubic cells of side h; every triangle is
// listed (CSR) in each cell its axis-aligned box overlaps. A query box [c - R, c + R] visits the
// cells it overlaps. A triangle spanning several visited cells is reported only from the first
// of them, the cell whose index is max(first cell of the triangle, first cell of the query) per
// axis, so no duplicates are ever produced and no per-query marks are needed: query_sphere is
// const, thread-safe and allocation-free once `out` has capacity for the result. Survivors are
// tested exactly (closed intervals: touching boxes overlap) and sorted ascending. Boxes are the
// tight triangle boxes; callers put their margin (skin, contact range) into R.
#pragma once

#include <array>
#include <vector>

#include "core/vec3.h"
#include "mesh/triangle_mesh.h"

namespace rheo {

class MeshGrid {
public:
    MeshGrid() = default;
    // cell_size <= 0 picks one automatically: the median over triangles of the largest box
    // extent, enlarged if needed to keep at most kMaxCells cells. Throws std::invalid_argument
    // for a non-finite cell size or a mesh with non-finite vertices.
    explicit MeshGrid(const TriangleMesh& mesh, double cell_size = 0.0);

    // Triangle ids whose box overlaps [centre - r, centre + r] (r = radius plus any margin),
    // ascending, unique. `out` is cleared first.
    void query_sphere(const Vec3& centre, double radius_plus_margin, std::vector<int>& out) const;

    double cell_size() const noexcept { return h_; }
    std::array<int, 3> cells() const noexcept { return n_; }
    std::size_t triangle_count() const noexcept { return boxes_.size(); }
    const MeshAabb& triangle_box(int t) const { return boxes_[static_cast<std::size_t>(t)]; }

    static constexpr long long kMaxCells = 1LL << 21;

private:
    int cell_of(double x, int axis) const noexcept;

    Vec3 origin_;
    double h_ = 1.0;
    std::array<int, 3> n_{0, 0, 0};
    std::vector<MeshAabb> boxes_;
    std::vector<std::array<int, 3>> first_cell_;  // lowest cell index per axis of each triangle
    std::vector<int> cell_offsets_;                // CSR over cells, size cells + 1
    std::vector<int> cell_triangles_;
};

}  // namespace rheo
