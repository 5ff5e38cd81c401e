# Host programs and libraries: planner, perception, stream, sim, the ergolift CLI.
ergolift_add_subdirectories()
