add_subdirectory(idl)
add_subdirectory(cli)
add_subdirectory(learner)
add_subdirectory(env)
