# A program outside ergc, built against an installed ergc by
# tests/install_test.sh: find_package and ergc::ergc are all it needs.
cmake_minimum_required(VERSION 3.22)
project(ergc_consumer LANGUAGES CXX)

find_package(ergc 0.4 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ergc::ergc)

# What the package gives a consumer, for the test to check that no
# dependency of ergc's (CGAL, Draco, tinygltf) leaks into it.
get_target_property(includes ergc::ergc INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(links ergc::ergc INTERFACE_LINK_LIBRARIES)
message(STATUS "ergc::ergc includes: ${includes}")
message(STATUS "ergc::ergc links: ${links}")
