# A firmware-style consumer of the installed trench_finder package (test/install/consumer_test.cmake
# installs the build tree, configures this project against it, builds and runs it).
cmake_minimum_required(VERSION 3.16)
project(trench_finder_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(trench_finder 0.1 REQUIRED)
add_executable(consumer consumer_main.cc)
target_link_libraries(consumer PRIVATE trench_finder::core)
if(trench_finder_NO_EXCEPTIONS)
  target_compile_options(consumer PRIVATE -fno-exceptions -fno-rtti)
endif()
