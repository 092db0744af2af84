# Tools: looking at a running system with DDS eyes (spy), and making scenarios (scenario).
add_subdirectory(spy)
add_subdirectory(scenario)
