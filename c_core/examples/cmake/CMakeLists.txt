# The FMS example built against an installed wxa package (make test-install):
#   cmake -S c_core/examples/cmake -B build/fms-cmake -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.13)
project(wxa_fms_example C)
find_package(wxa 0.1 REQUIRED CONFIG)
add_executable(fms_example ../fms_loop.c ../fms_main.c)
target_link_libraries(fms_example PRIVATE wxa::wxa)
set_target_properties(fms_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
