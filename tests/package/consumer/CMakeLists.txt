# A project of someone else's: it finds the installed hexref package and links hexref::hexref, nothing more.
cmake_minimum_required(VERSION 3.20)
project(hexref_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hexref 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexref::hexref)
