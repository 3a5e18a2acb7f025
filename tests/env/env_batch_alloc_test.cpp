// EnvBatch::step (including auto-resets) allocates nothing: counted by a
// replaced global operator new in this test binary only.
// GCC pairs the inlined replacement delete (free) with `new` expressions and
// warns; the pair is consistent here (malloc/free behind both).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "env/env_batch.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace swarmrl::env {
namespace {

// `steps` steps of uniformly random actions: the heap allocations made while
// stepping (the action buffer is made before counting) and the episodes that
// ended.
struct RandomSteps {
  long allocations = 0, finished = 0;
};
RandomSteps step_randomly(EnvBatch& batch, int steps) {
  std::vector<std::int32_t> actions(batch.num_agents());
  Rng rng(1);
  RandomSteps r;
  const long before = g_allocations.load();
  for (int t = 0; t < steps; ++t) {
    for (auto& a : actions) a = static_cast<std::int32_t>(rng.uniform_int(4));
    batch.step(actions.data());
    r.finished += static_cast<long>(batch.finished().size());
  }
  r.allocations = g_allocations.load() - before;
  return r;
}

TEST(EnvBatchAllocation, StepAndAutoResetAllocateNothing) {
  for (int uavs : {1, 2, 4}) {
    pb::EnvConfig c;
    c.set_num_uavs(uavs);
    c.set_wind(uavs == 4 ? pb::CONTINUOUS : pb::CARDINAL);
    EnvBatch batch(Scenario::from_config(c), 16, 3);
    const RandomSteps r = step_randomly(batch, 3000);
    EXPECT_EQ(r.allocations, 0) << uavs << " UAVs";
    EXPECT_GT(r.finished, 100);
  }
}

// LOCAL observations (the coverage map's blocks, the nearest-neighbour sort,
// the swarm summary) and swarms up to 64 UAVs allocate nothing either.
TEST(EnvBatchAllocation, LocalObservationAndLargeSwarmsAllocateNothing) {
  struct Case {
    int width, height, uavs;
    pb::ObservationKind kind;
  };
  for (const Case& k : {Case{10, 10, 2, pb::LOCAL}, Case{7, 9, 16, pb::LOCAL},
                        Case{32, 32, 64, pb::LOCAL}, Case{32, 32, 64, pb::PAPER}}) {
    pb::EnvConfig c;
    c.set_width(k.width);
    c.set_height(k.height);
    c.set_num_uavs(k.uavs);
    c.set_observation(k.kind);
    c.set_neighbours(5);
    EnvBatch batch(Scenario::from_config(c), 4, 3);
    const RandomSteps r = step_randomly(batch, 1500);
    EXPECT_EQ(r.allocations, 0) << k.uavs << " UAVs " << pb::ObservationKind_Name(k.kind);
    EXPECT_GT(r.finished, 20);  // auto-resets ran
  }
}

// With every dynamic (wear, wear-out, sudden failures, wind shifts) on, a step
// still allocates nothing, failures and wind shifts included.
TEST(EnvBatchAllocation, DynamicScenarioAllocatesNothing) {
  for (const pb::WindMode wind : {pb::CARDINAL, pb::CONTINUOUS}) {
    pb::EnvConfig c;
    c.set_wind(wind);
    c.set_wear_head(3);
    c.set_wear_cross(1);
    c.set_wear_tail(2);
    c.set_wearout_max(0.6);
    c.set_sudden_failure_prob(1);
    c.set_sudden_failure_last_step(3);
    c.set_wind_shift_prob(1);
    c.set_wind_shift_last_step(3);
    EnvBatch batch(Scenario::from_config(c), 16, 3);
    std::vector<std::int32_t> actions(batch.num_agents());
    Rng rng(1);
    const long before = g_allocations.load();
    long finished = 0, failures = 0;
    for (int t = 0; t < 3000; ++t) {
      for (auto& a : actions) a = static_cast<std::int32_t>(rng.uniform_int(4));
      batch.step(actions.data());
      finished += static_cast<long>(batch.finished().size());
      for (int k = 0; k < batch.num_envs(); ++k) {
        for (int u = 0; u < batch.num_uavs(); ++u) failures += batch.env(k).failed_last_step(u);
      }
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << pb::WindMode_Name(wind);
    EXPECT_GT(finished, 100);
    EXPECT_GT(failures, 10);  // the failure path ran
  }
}

}  // namespace
}  // namespace swarmrl::env
