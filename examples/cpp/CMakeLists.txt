# A consumer of the installed modalcpp package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/modalcpp/is/installed
cmake_minimum_required(VERSION 3.18...3.31)
project(modalcpp_consumer LANGUAGES CXX)

find_package(modalcpp CONFIG REQUIRED)

enable_testing()
foreach(example three_dof_modes impact_dipped_joint)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE modalcpp::modalcpp)
  add_test(NAME ${example} COMMAND ${example})
endforeach()
