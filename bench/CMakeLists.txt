# Google Benchmark binaries (bin/bench_*); end-to-end figures come from the
# `swarmrl bench <area>` subcommands.
add_executable(bench_learner learner_bench.cpp)
target_link_libraries(bench_learner PRIVATE swarmrl_learner benchmark::benchmark swarmrl_warnings)
# Env step throughput (paper scenario, random actions, one thread).
add_executable(bench_env env_bench.cpp)
target_link_libraries(bench_env PRIVATE swarmrl_env benchmark::benchmark swarmrl_warnings)
# Transport latency / throughput between two processes, any vendor pair
# (bench/transport_vs_ddsperf.sh runs it beside Cyclone's ddsperf).
add_executable(bench_transport transport_bench.cpp)
target_link_libraries(bench_transport PRIVATE swarmrl_transport CLI11::CLI11 swarmrl_warnings)
