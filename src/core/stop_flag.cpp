// stop_flag.cpp: see stop_flag.h.
#include "core/stop_flag.h"

namespace rheo {

std::atomic<bool> g_stop_requested{false};
std::atomic<bool> g_stop_cooperative{false};

}  // namespace rheo
