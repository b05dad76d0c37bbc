# Thin executables: the `trustfly` command line and one process per service.
add_subdirectory(trustfly)
