# Simulation: the MuJoCo world built from the model IR, and the virtual drives.
ergolift_add_subdirectories()
