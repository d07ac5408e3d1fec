// team_balance.cpp: see team_balance.h.
#include "step/team_balance.h"

#include <algorithm>
#include <cmath>

#include "state/team_rows.h"

namespace rheo {

void prepare_team_split(State& s, int nt) {
    TeamSplit& ts = s.team;
    if (nt <= 1) {
        ts.threads = 0;
        return;
    }
    if (ts.threads == nt && ts.sorts == s.sort.sorts) return;
    ts.threads = 0;  // first_row_of_share below must not read the old bounds
    for (int t = 0; t <= nt; ++t) ts.first[static_cast<std::size_t>(t)] = first_row_of_share(s, t, nt);
    std::fill(ts.busy.begin(), ts.busy.end(), 0.0);
    ts.steps = 0;
    ts.since_made = 0;
    ts.sorts = s.sort.sorts;
    ts.threads = nt;
}

void rebalance_team_split(State& s) {
    TeamSplit& ts = s.team;
    const int nt = ts.threads;
    if (nt <= 1) return;
    ++ts.since_made;
    if (++ts.steps < kTeamRebalanceInterval) return;
    ts.steps = 0;
    const auto busy = [&](int t) {
        return ts.busy[static_cast<std::size_t>(t) * TeamSplit::kStride + TeamSplit::kBusy];
    };
    double total = 0;
    for (int t = 0; t < nt; ++t) total += busy(t);
    // Fewest rows a thread keeps, so that its cost per row stays measurable.
    const int min_rows = std::max(1, std::min(64, s.n / (4 * nt)));
    if (total > 0 && s.n >= nt * min_rows) {
        // Cumulative cost is piecewise linear in the row: thread t's busy time spread evenly
        // over its rows. New bound k: where it reaches k/nt of the total; move half way there.
        int t = 0;
        double below = 0;  // cost of the ranges before thread t's
        const std::vector<int>& first = ts.first;
        std::vector<int>& next = ts.next;
        next[0] = 0;
        next[static_cast<std::size_t>(nt)] = s.n;
        for (int k = 1; k < nt; ++k) {
            const double target = total * k / nt;
            while (t < nt - 1 && below + busy(t) < target) below += busy(t++);
            const int lo = first[static_cast<std::size_t>(t)], hi = first[static_cast<std::size_t>(t) + 1];
            const double share = busy(t) > 0 ? (target - below) / busy(t) : 0.5;
            const double ideal = lo + std::clamp(share, 0.0, 1.0) * (hi - lo);
            const int old = first[static_cast<std::size_t>(k)];
            int moved = static_cast<int>(std::lround(0.5 * (old + ideal)));
            moved = std::clamp(moved, next[static_cast<std::size_t>(k) - 1] + min_rows, s.n - (nt - k) * min_rows);
            next[static_cast<std::size_t>(k)] = moved;
        }
        std::copy_n(next.begin(), nt + 1, ts.first.begin());
    }
    for (int t = 0; t < nt; ++t) ts.busy[static_cast<std::size_t>(t) * TeamSplit::kStride + TeamSplit::kBusy] = 0.0;
}

}  // namespace rheo
