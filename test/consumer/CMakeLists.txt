# A project that uses an installed ctopprm the way a user's would.
cmake_minimum_required(VERSION 3.16)
project(ctopprm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ctopprm 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ctopprm::ctopprm)
add_executable(scene_consumer scene_main.cpp)
target_link_libraries(scene_consumer PRIVATE ctopprm::scene)
