// state_bytes.h: a State as the bytes of its checkpointed fields (state/state_fields.h), the
// timing profile left out, for bit-for-bit comparisons of two states in tests.
#pragma once

#include <string>

#include "io/binary_io.h"
#include "state/state.h"
#include "state/state_fields.h"

namespace rheo::test {

inline std::string state_bytes(const State& s) {
    State t = s;
    t.profile = Profile{};
    ByteWriter w;
    for_each_field(t, w);
    return w.bytes();
}

}  // namespace rheo::test
