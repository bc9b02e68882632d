add_subdirectory(voltra)
