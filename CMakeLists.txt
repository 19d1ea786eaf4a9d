cmake_minimum_required(VERSION 3.25)
project(lumis LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# We never read errno after a math call; without this, every sqrt and pow keeps a slow path
# that sets it, and sqrt cannot become one instruction.
add_compile_options(-fno-math-errno)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(Imath REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The library: one folder per concept of the lecture (see DESIGN.md).
file(GLOB_RECURSE LUMIS_SOURCES CONFIGURE_DEPENDS src/lumis/*.cpp)
add_library(lumis STATIC ${LUMIS_SOURCES})
target_include_directories(lumis PUBLIC src)
target_link_libraries(lumis PUBLIC embree TBB::tbb OpenEXR::OpenEXR Imath::Imath PNG::PNG
                      fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

file(GLOB LUMIS_APP_SOURCES CONFIGURE_DEPENDS apps/lumis/*.cpp)
add_executable(lumis_cli ${LUMIS_APP_SOURCES})
set_target_properties(lumis_cli PROPERTIES OUTPUT_NAME lumis)
target_link_libraries(lumis_cli PRIVATE lumis CLI11::CLI11)

enable_testing()
add_subdirectory(tests)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
