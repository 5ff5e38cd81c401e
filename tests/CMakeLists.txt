find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Where tests find the project's models and the read-only reference models.
set(ERGOLIFT_TEST_DEFINITIONS
    ERGOLIFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ERGOLIFT_REFERENCE_DIR="${ERGOLIFT_REFERENCE_DIR}")

ergolift_add_subdirectories()
