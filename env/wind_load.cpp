#include "env/wind_load.h"

#include <algorithm>

namespace swarmrl::env {

void WindLoadCounts::add_step(const CoverageEnv& env) {
  // Every UAV that flew the step is among the changed ones (the others were
  // inactive through it), so a step costs what its flying UAVs do.
  const int* changed = env.changed_uavs();
  const int n = env.num_changed_uavs();
  bool any_good = false, any_bad = false;
  double lo = 2, hi = -1;
  for (int c = 0; c < n; ++c) {
    const int i = changed[c];
    if (!env.acted_last_step(i)) continue;
    (env.good_at_step_start(i) ? any_good : any_bad) = true;
    lo = std::min(lo, env.step_start_condition(i));
    hi = std::max(hi, env.step_start_condition(i));
  }
  if (!(any_good && any_bad && hi - lo >= 0.5 - 1e-9)) return;
  for (int c = 0; c < n; ++c) {
    const int i = changed[c];
    if (!env.acted_last_step(i) || env.crashed_last_step(i)) continue;  // no move
    (env.good_at_step_start(i) ? good : bad)[static_cast<int>(env.move_load_class(i))] += 1;
  }
}

}  // namespace swarmrl::env
