# A consumer of the installed modalcpp package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/modalcpp/is/installed
cmake_minimum_required(VERSION 3.18...3.31)
project(modalcpp_consumer LANGUAGES CXX)

find_package(modalcpp CONFIG REQUIRED)

add_executable(three_dof_modes three_dof_modes.cpp)
target_link_libraries(three_dof_modes PRIVATE modalcpp::modalcpp)

enable_testing()
add_test(NAME three_dof_modes COMMAND three_dof_modes)
