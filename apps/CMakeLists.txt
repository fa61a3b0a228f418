add_subdirectory(cli_support)
add_subdirectory(eclat)
