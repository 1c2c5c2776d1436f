# A project that uses an installed cavoid exactly as the README says.
cmake_minimum_required(VERSION 3.25)
project(cavoid_consumer LANGUAGES CXX)
find_package(cavoid 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cavoid::cavoid)
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE cavoid::cavoid)
