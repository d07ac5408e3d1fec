// team_balance.h: moves the rows of the step's threads (state/team_rows.h) so that each thread
// is busy for the same time.
//
// The cost of a row is not known in advance: pair entries that touch cost more than those that
// do not, the mesh work is where the blade is, and a cache line that must come from the other
// core costs more than the arithmetic. So each thread measures its busy time in the step's
// second region (its waits at barriers excluded), and every kInterval steps the bounds move
// half way to where the measured cost per row, taken as uniform within each thread's range,
// would split the total evenly. Results never depend on the bounds (every row is computed the
// same way by whichever thread owns it), so the timing noise that steers them cannot change a
// bit. The split starts from even shares of the half list's entries, and again after a spatial
// sort (it re-orders the rows) or a change of team size.
#pragma once

#include "state/state.h"

namespace rheo {

// Before a region of `nt` threads: (re)makes s.team for nt threads if it was made for another
// size or before the last spatial sort. Never allocates: nt is at most the capacity make_state
// gave it (step/step_context.h's team_size).
void prepare_team_split(State& s, int nt);

// After the step's second region, with each thread's busy time added to s.team.busy: counts
// the step and, every kInterval steps, moves the bounds.
void rebalance_team_split(State& s);

inline constexpr int kTeamRebalanceInterval = 20;

}  // namespace rheo
