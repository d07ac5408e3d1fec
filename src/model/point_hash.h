// point_hash.h: points hashed into cubic cells, for the neighbourhood searches of compile time
// (the initial-overlap check, random placement); not the time step's neighbour grid
// (collide/neighbor_list.h).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

#include "core/vec3.h"

namespace rheo {

class PointHash {
public:
    explicit PointHash(double cell) : cell_(cell) {}

    void insert(const Vec3& x, std::size_t index) { cells_[key(x)].push_back(index); }

    // Calls f(index) for the points of the 27 cells around x (cell order, then insertion order)
    // until f returns true; true if it did. With a cell of at least the largest interaction
    // distance, every point that can interact with x is visited.
    template <class F>
    bool any_near(const Vec3& x, F&& f) const {
        const auto k = key(x);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find({k[0] + dx, k[1] + dy, k[2] + dz});
                    if (it == cells_.end()) continue;
                    for (std::size_t i : it->second)
                        if (f(i)) return true;
                }
        return false;
    }

private:
    std::array<long, 3> key(const Vec3& x) const {
        return {static_cast<long>(std::floor(x.x / cell_)), static_cast<long>(std::floor(x.y / cell_)),
                static_cast<long>(std::floor(x.z / cell_))};
    }

    double cell_;
    std::map<std::array<long, 3>, std::vector<std::size_t>> cells_;
};

}  // namespace rheo
