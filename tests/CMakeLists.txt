add_subdirectory(idl)
add_subdirectory(cli)
