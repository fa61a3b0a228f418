add_subdirectory(eclat)
