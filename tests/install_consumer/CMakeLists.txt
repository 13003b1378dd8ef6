# A tiny simulator loop built against an installed scriptmotion (tests/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(scriptmotion_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(scriptmotion 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE scriptmotion::scriptmotion)
