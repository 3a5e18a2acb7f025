# The include graph follows the arrows of docs/design.md (reads the source tree).
swarmrl_add_test(architecture_test SOURCES architecture_test.cpp include_graph.cpp LABELS unit)
