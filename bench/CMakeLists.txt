# Google Benchmark binaries (bin/bench_*); end-to-end figures come from the
# `swarmrl bench <area>` subcommands.
add_executable(bench_learner learner_bench.cpp)
target_link_libraries(bench_learner PRIVATE swarmrl_learner benchmark::benchmark swarmrl_warnings)
