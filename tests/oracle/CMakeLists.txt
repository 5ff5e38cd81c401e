# Oracles for the generated kernels: MuJoCo 2.2.2, Orocos KDL, finite differences, urdfdom.
add_executable(test_mjcf_builder test_mjcf_builder.cpp)
target_link_libraries(test_mjcf_builder PRIVATE ergolift_mjcf GTest::gtest_main)
gtest_discover_tests(test_mjcf_builder)
