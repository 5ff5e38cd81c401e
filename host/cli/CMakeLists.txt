# The `ergolift` program: one command for the host's jobs, each a subcommand that its own
# component implements.
add_executable(ergolift main.cpp)
target_link_libraries(ergolift PRIVATE ergolift_plan_command ergolift_sim_loop ergolift_stream)
