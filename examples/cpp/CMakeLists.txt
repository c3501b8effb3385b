# A consumer of the installed modalcpp package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/modalcpp/is/installed
cmake_minimum_required(VERSION 3.18...3.31)
project(modalcpp_consumer LANGUAGES CXX)

find_package(modalcpp CONFIG REQUIRED)

enable_testing()
foreach(example three_dof_modes impact_dipped_joint accuracy_study fe_wheel_band_modes)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE modalcpp::modalcpp)
endforeach()
add_test(NAME three_dof_modes COMMAND three_dof_modes)
add_test(NAME impact_dipped_joint COMMAND impact_dipped_joint)
add_test(NAME accuracy_study COMMAND accuracy_study 20)  # 20 ms of the default case
add_test(NAME fe_wheel_band_modes COMMAND fe_wheel_band_modes
  "${CMAKE_CURRENT_SOURCE_DIR}/../models/disc_wheel")
