# Tools for looking at a running system with DDS eyes.
add_subdirectory(spy)
