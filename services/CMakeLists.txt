# add_subdirectory(cli)
