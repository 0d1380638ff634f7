# A program that uses an installed libdrawbar through its CMake package:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/where/drawbar/is
#   cmake --build build-example && ./build-example/solve_standard
# -DDRAWBAR_EXAMPLE_STATIC=ON links libdrawbar.a instead of libdrawbar.so.
cmake_minimum_required(VERSION 3.18)
project(drawbar_examples LANGUAGES C)

option(DRAWBAR_EXAMPLE_STATIC "Link the static libdrawbar.a" OFF)
find_package(drawbar 0.1 REQUIRED)

add_executable(solve_standard solve_standard.c)
if(DRAWBAR_EXAMPLE_STATIC)
  target_link_libraries(solve_standard PRIVATE drawbar::drawbar_static)
else()
  target_link_libraries(solve_standard PRIVATE drawbar::drawbar)
endif()
